#!/usr/bin/env bash
# The drawing callbacks, the scene drawing, the agents and the editor's model compile without
# Box2D: none of their headers reaches box2d/ (the layers of docs/ARCHITECTURE.md).
# Usage: box2d_free_headers.sh CXX SOURCE_DIR EIGEN_INCLUDE_DIR
set -euo pipefail
cxx=$1
src=$2
eigen=$3
status=0
for h in core/draw/debug_draw.hpp core/draw/scene_draw.hpp core/sim/agents.hpp core/sim/trajectory.hpp \
         editor/edit_draw.hpp editor/editor_session.hpp; do
  if echo "#include \"$h\"" | "$cxx" -std=c++17 -I"$src" -I"$eigen" -x c++ -fsyntax-only -H - 2>&1 | grep -q 'box2d/'; then
    echo "$h includes Box2D" >&2
    status=1
  fi
done
exit $status
