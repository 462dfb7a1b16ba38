#!/usr/bin/env bash
# Regenerates the README's pictures in examples/gallery/ (face, deformations, effects, viewer),
# under Xvfb. Run after changing the face or the calibration, then look at every picture.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=examples/gallery
x() { xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$@"; }
# The picture tests write into SFAE_GALLERY_DIR when it is set.
SFAE_GALLERY_DIR="$(pwd)/$out" x build/bin/sfae_gui_tests \
  --gtest_filter='FaceGallery.*:DeformPictures.*:FxPictures.*'
sfae=build/bin/sfae
x $sfae view --screenshot $out/viewer_weights.png --overlay ellipsoids,weights --select-fap 53 --set 53=200
x $sfae view --screenshot $out/viewer_areas.png --overlay areas,ellipsoids,group --select-fap 31 --page 4
x $sfae view --screenshot $out/viewer_feature_points.png --overlay fps --camera three-quarter --page 8
x $sfae view --screenshot $out/viewer_help.png --help-overlay --expression joy,40 --page 1
echo "gallery: pictures in $out"
