#!/usr/bin/env bash
# No function of 100 lines or more in core, app, editor or render (the style rule): a long
# function is a list of named steps waiting to be written. Lengths are Universal Ctags' (its
# end line minus its line plus one), as the shape review measures them. Fails naming every
# function that reaches the limit and is not a listed exception.
# Usage: function_lengths.sh SOURCE_DIR
set -euo pipefail
cd "$1"
limit=100

# Known exceptions, as FILE:FUNCTION (none today; an entry needs its reason beside it).
exceptions=()

ctags=$(command -v ctags-universal || command -v ctags || true)
if [[ -z $ctags ]] || ! "$ctags" --version 2>/dev/null | grep -q "Universal Ctags"; then
  echo "function_lengths: needs Universal Ctags (Debian: universal-ctags, installed by scripts/setup)" >&2
  exit 1
fi

declare -A excepted
for e in "${exceptions[@]}"; do excepted[$e]=1; done
declare -A seen
status=0
count=0
while IFS=$'\t' read -r length file name line; do
  count=$((count + 1))
  ((length >= limit)) || continue
  if [[ -n ${excepted[$file:$name]+set} ]]; then
    seen[$file:$name]=1
    continue
  fi
  echo "$file:$line: $name has $length lines (the limit is $((limit - 1))): split it into named steps" >&2
  status=1
done < <("$ctags" -R --kinds-c++=f --fields=+ne -f - core app editor render |
  awk -F'\t' '{ line = ""; end = "";
                for (i = 4; i <= NF; i++) { if ($i ~ /^line:/) line = substr($i, 6); if ($i ~ /^end:/) end = substr($i, 5) }
                if (line != "" && end != "") print end - line + 1 "\t" $2 "\t" $1 "\t" line }')
if ((count < 1000)); then
  echo "function_lengths: ctags listed only $count functions: not the tree it should read" >&2
  exit 1
fi
for e in "${exceptions[@]}"; do
  [[ -n ${seen[$e]+set} ]] || echo "function_lengths: note: $e is under $limit lines now: drop it from the exceptions in $0"
done
((status == 0)) && echo "function_lengths: $count functions, none of $limit lines or more outside ${#exceptions[@]} exceptions"
exit $status
