#!/usr/bin/env bash
# Box2D stays behind core/sim: no header outside core/sim reaches box2d/ (core/sim/world.hpp
# only declares Box2D's types; the sources of core/sim include it). Every header of core, app,
# editor and render is preprocessed alone and its include list searched; episode.hpp and
# trainer.hpp, which most of the code includes, are among them. A header that cannot be found
# (ImGui in a build without the GUI; Eigen, which is not searched: it never includes Box2D and
# preprocessing it would be most of the time) counts as reaching nothing.
# Usage: box2d_free_headers.sh CXX SOURCE_DIR
set -euo pipefail
cxx=$1
src=$2
cd "$src"

reaches_box2d() {  # file: does preprocessing it alone include anything of box2d/?
  local deps
  deps=$("$cxx" -std=c++17 -I"$src" -x c++ -M -MG "$1" 2>/dev/null) || true
  [[ $deps == *box2d/* ]]
}

# The check itself: world.cpp does include Box2D, so a broken compiler call cannot pass.
if ! reaches_box2d core/sim/world.cpp; then
  echo "box2d_free_headers: core/sim/world.cpp does not reach box2d/ here: the check is broken" >&2
  exit 2
fi

status=0
checked=0
for h in core/sim/episode.hpp \
         $(find core app editor render \( -name '*.hpp' -o -name '*.h' \) -not -path 'core/sim/*' | sort); do
  checked=$((checked + 1))
  if reaches_box2d "$h"; then
    echo "$h includes Box2D" >&2
    status=1
  fi
done
((status == 0)) && echo "box2d_free_headers: none of $checked headers outside core/sim (episode.hpp included) reaches Box2D"
exit $status
