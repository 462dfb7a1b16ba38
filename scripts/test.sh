#!/usr/bin/env bash
# Sets SFAE up (scripts/setup.sh) and runs the whole test suite: unit tests, command-line tests
# and, under Xvfb, the rendering tests.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build=${SFAE_BUILD_DIR:-build}
cd "$build"
ctest --output-on-failure -j "$(nproc)" "$@"
