#!/usr/bin/env bash
# with-xvfb.sh COMMAND...: runs COMMAND under a fresh Xvfb server of its own. Unlike
# `xvfb-run -a`, which picks a display number first and starts the server after (two tests
# started together can pick the same number: "bad X server connection"), the server chooses a
# free display itself (-displayfd) and says which, so parallel tests never collide.
set -uo pipefail
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$dir/display" 2>"$dir/log" &
server=$!
for _ in $(seq 200); do
  [ -s "$dir/display" ] && break
  kill -0 "$server" 2>/dev/null || break
  sleep 0.05
done
if [ ! -s "$dir/display" ]; then
  echo "with-xvfb.sh: Xvfb did not start:" >&2
  cat "$dir/log" >&2
  exit 1
fi
DISPLAY=":$(head -1 "$dir/display")" "$@"
status=$?
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
exit $status
