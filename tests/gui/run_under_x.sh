#!/bin/sh
# Runs a command with an X display: as is when DISPLAY is set, else under xvfb-run with a
# 1280x720 screen (Mesa llvmpipe gives the OpenGL 3.3 core context).
if [ -n "$DISPLAY" ]; then exec "$@"; fi
exec xvfb-run -a -s "-screen 0 1280x720x24" "$@"
