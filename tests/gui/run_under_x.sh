#!/bin/sh
# Runs a command with an X display: as is when DISPLAY is set, else under an Xvfb of its own
# with a 1280x720 screen (Mesa llvmpipe gives the OpenGL 3.3 core context), and exits with the
# command's status.
#
# Not xvfb-run: under `ctest -j2` its cleanup failed now and then ("xvfb-run: error: problem
# while cleaning up temporary directory", status 5 instead of the command's), most often after a
# studio that exits at once (the `crash` of an input script, status 70): Xvfb signals its parent
# (SIGUSR1) when its last client leaves, and xvfb-run takes the signal while it removes its
# temporary directory. `xvfb-run -a` also picks its display number by looking for free lock
# files, which two tests starting together can both pick. Here Xvfb picks a free display itself
# (-displayfd) and writes its number once it accepts connections; nothing is shared between
# tests but /tmp/.X11-unix.
if [ -n "$DISPLAY" ]; then exec "$@"; fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/sfgm-x.XXXXXX") || exit 1
mkfifo "$dir/display"
Xvfb -displayfd 3 -screen 0 1280x720x24 -nolisten tcp 3>"$dir/display" 2>"$dir/xvfb.log" &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null; rm -rf "$dir"' EXIT
trap 'exit 143' TERM INT
# The number arrives when the server is ready; end of file (no number) means it did not start.
read -r number <"$dir/display"
if [ -z "$number" ]; then
  echo "run_under_x.sh: Xvfb did not start:" >&2
  cat "$dir/xvfb.log" >&2
  exit 1
fi
DISPLAY=":$number" "$@"
status=$?
kill "$xvfb" 2>/dev/null
wait "$xvfb" 2>/dev/null
exit "$status"
