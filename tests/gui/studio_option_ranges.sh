#!/bin/sh
# sfgm-studio refuses out-of-range numbers on its command line before it opens a window:
# exit status non-zero, one line naming the option and its range. Usage: STUDIO
set -u
studio=$1
status=0
refuse() {  # OPTION VALUE TEXT
  out=$("$studio" --no-settings "$1" "$2" 2>&1) && { echo "FAIL $1 $2 was accepted"; status=1; return; }
  case $out in
    *"$1"*"$3"*) echo "ok   $1 $2: $(echo "$out" | head -n 1)" ;;
    *) echo "FAIL $1 $2: $out"; status=1 ;;
  esac
}
refuse --width 1e9 "from 320 to 16384"
refuse --height -5 "from 240 to 16384"
refuse --frames 0 "from 1 to 100000"
refuse --bench-frames 2.5 "whole number"
refuse --train-episodes 99999999999 "from 0 to 10000000"
refuse --seed 5abc "from 0 to 18446744073709551615"
refuse --autosave-period inf "from 0.1 to 86400"
refuse --frame-dt 2 "from 0 to 1"
refuse --script-wait-limit 0 "from 0.1 to 86400"
exit $status
