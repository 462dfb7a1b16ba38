#!/usr/bin/env bash
# Sets SFAE up (scripts/setup.sh) and runs the main job on the built-in face.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
exec build/bin/sfae info --fap examples/fap/smile.fap
