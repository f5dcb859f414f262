#!/usr/bin/env bash
# The studio's headless library (app/studio/core, sfgm_studio_core; docs/ARCHITECTURE.md)
# includes neither GL, GLFW nor ImGui, nor the studio's GUI side or the renderer: it names every
# include that does.
# Usage: studio_core_headless.sh SOURCE_DIR
set -euo pipefail
cd "$1/app/studio/core"
bad=$(grep -nE '^\s*#\s*include\s*[<"](GL/|GLFW/|imgui|backends/|render/|app/studio/[a-z_]+\.hpp)' -- *.hpp *.cpp || true)
if [ -n "$bad" ]; then
  echo "app/studio/core includes GUI headers:"
  echo "$bad"
  exit 1
fi
echo "app/studio/core: no GL, GLFW, ImGui or renderer include"
