#!/usr/bin/env bash
# Sets SFAE up (scripts/setup.sh) and runs the whole test suite through CTest: unit and
# command-line tests, the Python tests, and the rendering tests on one shared Xvfb server; then
# the same suite built with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh,
# in build-asan) and every libFuzzer target for a bounded time (scripts/fuzz.sh --ci).
# SFAE_QUICK=1 stops after the first stage (a developer's quick check; CI runs all three).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build=${SFAE_BUILD_DIR:-build}

# One X server for every rendering test (many xvfb-run -a at once race for display numbers).
xvfb_pid=""
if [ -z "${DISPLAY:-}" ] || ! xdpyinfo >/dev/null 2>&1; then
  for n in $(seq 90 130); do
    [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ] && continue
    # -noreset: by default Xvfb resets when its last client disconnects, and a window opened
    # during the reset fails ("bad X server connection"): a test opening windows one after
    # another failed at random.
    Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp -noreset >/dev/null 2>&1 &
    xvfb_pid=$!
    export DISPLAY=":$n"
    for _ in $(seq 50); do xdpyinfo >/dev/null 2>&1 && break; sleep 0.1; done
    xdpyinfo >/dev/null 2>&1 && break
    kill "$xvfb_pid" 2>/dev/null || true
    xvfb_pid=""
    unset DISPLAY
  done
fi
trap '[ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true' EXIT

(cd "$build" && ctest --output-on-failure -j "$(nproc)" "$@")

if [ -z "${SFAE_QUICK:-}" ]; then
  echo "test.sh: the suite under AddressSanitizer and UndefinedBehaviorSanitizer (build-asan)"
  scripts/sanitize.sh "$@"
  echo "test.sh: every fuzz target for ${SFAE_FUZZ_SECONDS:-60} s"
  scripts/fuzz.sh --ci
fi
