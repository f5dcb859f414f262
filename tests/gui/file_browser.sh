#!/bin/sh
# gui_file_browser: file_browser.script in a fresh directory, then the --info files it wrote.
# Usage: file_browser.sh RUN_UNDER_X STUDIO GUI_CHECK SCENARIOS_DIR OUT_DIR SCRIPT_DIR
set -e
X=$1 STUDIO=$2 CHECK=$3 SCENARIOS=$4 OUT=$5/browse SCRIPTS=$6
rm -rf "$OUT"
mkdir -p "$OUT/sub/deeper"
cp "$SCENARIOS/test_indoor.json" "$OUT/sub/indoor.json"
cp "$SCENARIOS/test_outdoor.json" "$OUT/b.json"
echo '{}' > "$OUT/c.jsonl"
echo png > "$OUT/d.png"
cd "$OUT"
"$X" "$STUDIO" "$SCENARIOS/test_outdoor.json" --no-settings --input-script "$SCRIPTS/file_browser.script"
"$CHECK" info browse_open.json "/file_dialog/directory=\"$OUT\"" '/file_dialog/entries=["sub/","b.json","c.jsonl"]'
"$CHECK" info browse_sub.json "/file_dialog/directory=\"$OUT/sub\"" '/file_dialog/entries=["deeper/","indoor.json"]'
"$CHECK" info browse_opened.json /file_dialog=null /title~indoor.json /live_scenario~indoor
"$CHECK" info browse_save.json "/file_dialog/directory=\"$OUT/sub\"" '/file_dialog/typed="indoor.json"' \
  '/file_dialog/entries=["deeper/","indoor.json"]'
"$CHECK" info browse_deeper.json "/file_dialog/directory=\"$OUT/sub/deeper\"" '/file_dialog/typed=""'
"$CHECK" info browse_saved.json /file_dialog=null
"$CHECK" info "$OUT/sub/deeper/copy.json" /name~indoor
