#!/usr/bin/env bash
# Runs a rendering test with an X display: the one in DISPLAY when it answers (scripts/test.sh
# starts a single Xvfb for the whole suite, so parallel tests never race for a display number),
# else a private Xvfb through xvfb-run.
if [ -n "${DISPLAY:-}" ] && xdpyinfo >/dev/null 2>&1; then
  exec "$@"
fi
# -noreset: without it the server resets whenever its last client disconnects, and a window
# opened during the reset fails with "bad X server connection" (tests open one after another).
exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"
