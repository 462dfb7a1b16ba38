#!/usr/bin/env bash
# Sets SFAE up (scripts/setup.sh) and runs the whole test suite: unit tests, command-line tests
# and, under Xvfb, the rendering tests; then the same suite built with AddressSanitizer and
# UndefinedBehaviorSanitizer (scripts/sanitize.sh, in build-asan) and every fuzz target for a
# bounded time (scripts/fuzz.sh --ci). Arguments go to the first ctest only (e.g. -R Fap);
# SFAE_QUICK=1 skips the sanitizer build and the fuzzing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build=${SFAE_BUILD_DIR:-build}
(cd "$build" && ctest --output-on-failure -j "$(nproc)" "$@")
[ -n "${SFAE_QUICK:-}" ] && exit 0
scripts/sanitize.sh
scripts/fuzz.sh --ci
