#!/usr/bin/env bash
# Sets SFAE up (scripts/setup.sh) and runs the main job on the built-in face: the interactive
# viewer playing examples/fap/smile.fap when there is a display; without one, the same job
# headless under Xvfb: pictures of the face and of every frame of the smile in ./sfae-demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
sfae=build/bin/sfae
$sfae info --model
if [ -n "${DISPLAY:-}" ]; then
  exec $sfae view --fap examples/fap/smile.fap
fi
echo "demo: no display; rendering headless under Xvfb into sfae-demo/"
mkdir -p sfae-demo
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" $sfae render --out sfae-demo/face_front.png --size 800x800
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" $sfae render --camera three-quarter --expression joy \
  --out sfae-demo/joy_three_quarter.png --size 800x800
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" $sfae view --screenshot sfae-demo/viewer.png \
  --overlay ellipsoids,weights --select-fap 53
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" $sfae render --fap examples/fap/smile.fap \
  --out sfae-demo/smile --size 640x480
echo "demo: pictures in $(pwd)/sfae-demo"
