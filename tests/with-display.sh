#!/usr/bin/env bash
# Runs a rendering test with an X display: the one in DISPLAY when it answers (scripts/test.sh
# starts a single Xvfb for the whole suite, so parallel tests never race for a display number),
# else a private Xvfb through xvfb-run.
if [ -n "${DISPLAY:-}" ] && xdpyinfo >/dev/null 2>&1; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
