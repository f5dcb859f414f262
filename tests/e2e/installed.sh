#!/usr/bin/env bash
# Installs the build into a temporary prefix and runs the installed binaries from another
# directory, so they must find the scenarios and the policy relative to themselves.
# Usage: installed.sh BUILD_DIR [RUN_UNDER_X]   (RUN_UNDER_X: also run the installed studio)
set -euo pipefail
build=$1
under_x=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
test -f "$tmp/prefix/share/sfgm/assets/ql-sfgm.policy"
test -f "$tmp/prefix/share/doc/sfgm/README.md"
"$tmp/prefix/bin/sfgm" bench --seconds 0.2 >/dev/null
"$tmp/prefix/bin/sfgm" validate | grep -q 'test_outdoor.json: OK'
# The CMA-ES tuning loads the pagmo module from PREFIX/lib/sfgm, found relative to the binary.
test -f "$tmp/prefix/lib/sfgm/libsfgm_pagmo_tuning.so"
"$tmp/prefix/bin/sfgm" train "$tmp/prefix/share/sfgm/scenarios/train_outdoor.json" --episodes 1 --tune-budget 4 \
    --tune-episodes 1 --quiet --out "$tmp/tuned.policy"
grep -aq "CMA-ES (pagmo2)" "$tmp/tuned.policy"
# The Python package, when built: PREFIX/lib/python3/dist-packages/sfgm (on Debian's path for the
# prefixes /usr and /usr/local; here, a temporary prefix, through PYTHONPATH), finding the shipped
# data and the tuning module under the prefix.
if [[ -d $tmp/prefix/lib/python3/dist-packages/sfgm ]]; then
  PYTHONPATH="$tmp/prefix/lib/python3/dist-packages" SFGM_DATA_DIR= SFGM_TUNING_MODULE= /usr/bin/python3 -c "
import os, sfgm
assert os.environ['SFGM_TUNING_MODULE'] == '$tmp/prefix/lib/sfgm/libsfgm_pagmo_tuning.so', os.environ['SFGM_TUNING_MODULE']
assert os.environ['SFGM_DATA_DIR'] == '$tmp/prefix/share/sfgm', os.environ['SFGM_DATA_DIR']
env = sfgm.GuideEnv('$tmp/prefix/share/sfgm/scenarios/test_narrow.json', max_steps=2)
env.reset(seed=1)
env.step(env.mid_levels())
"
fi
if [[ -n $under_x && -x $tmp/prefix/bin/sfgm-studio ]] && { [[ -n ${DISPLAY:-} ]] || command -v xvfb-run >/dev/null; }; then
  # The default scenario comes from the install prefix; the screenshot shows it loaded (the
  # robot drawn where --info puts it, not merely a file: a blank frame fails gui_check).
  "$under_x" "$tmp/prefix/bin/sfgm-studio" --no-settings --screenshot "$tmp/shot.png" --info "$tmp/shot.json" \
      --frames 2 >/dev/null
  "$build/tests/gui_check" screenshot "$tmp/shot.png" "$tmp/shot.json" >/dev/null
fi
echo "installed: sfgm and the shipped data work from $tmp/elsewhere"
