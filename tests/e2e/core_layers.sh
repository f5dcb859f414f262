#!/usr/bin/env bash
# The layers of core (docs/ARCHITECTURE.md, "Modules"): a folder of core includes only its own
# headers and those of the folders below it, and nothing of the folders outside core (app,
# editor, render). Fails naming every include that points up, sideways, outside, or into a
# folder of core that has no layer yet.
# Usage: core_layers.sh SOURCE_DIR
set -euo pipefail
cd "$1"

# The order, lowest first. Folders on one line are peers: neither includes the other.
layers=(
  "base"
  "model"
  "sim"
  "learn draw"
  "io"
  "gen"
  "report"
)

declare -A level
for i in "${!layers[@]}"; do
  for folder in ${layers[$i]}; do level[$folder]=$i; done
done

status=0
for dir in core/*/; do
  folder=$(basename "$dir")
  if [[ -z ${level[$folder]+set} ]]; then
    echo "core/$folder has no layer: add it to the order in $0" >&2
    status=1
  fi
done

while IFS=: read -r file line text; do
  from=${file#core/}
  from=${from%%/*}
  [[ $text =~ \"([^\"]+)\" ]] || continue
  target=${BASH_REMATCH[1]}
  case $target in
    core/*/*) to=${target#core/}; to=${to%%/*} ;;
    app/* | editor/* | render/*)
      echo "$file:$line: includes $target, outside core" >&2
      status=1
      continue
      ;;
    *) continue ;;  # a header beside the file, or a third-party one
  esac
  [[ $to == "$from" ]] && continue
  if [[ -z ${level[$to]+set} ]]; then
    echo "$file:$line: includes $target, in core/$to, which has no layer" >&2
    status=1
  elif ((level[$to] >= level[$from])); then
    echo "$file:$line: core/$from includes $target: core/$to is not below core/$from" >&2
    status=1
  fi
done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' core --include='*.hpp' --include='*.cpp' \
         --include='*.h' --include='*.inl')

((status == 0)) && echo "core_layers: every include of core points down (${layers[*]})"
exit $status
