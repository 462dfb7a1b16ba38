#!/bin/sh
# Writes a fixed set of SFAE outputs into DIR, so a refactoring can show that it changed none:
#   scripts/identity.sh /tmp/before; (change the code, rebuild); scripts/identity.sh /tmp/after
#   cmp each file (scripts/identity.sh --compare /tmp/before /tmp/after does it).
# Covers the default face, a posed face (every effect filter on), a loaded head with its derived
# rig, a FAP file's frames, glTF, and a rendered frame.
set -eu
if [ "${1:-}" = "--compare" ]; then
  [ $# -eq 3 ] || { echo "usage: $0 --compare DIR_A DIR_B" >&2; exit 2; }
  status=0
  for f in "$2"/*; do
    b="$3/$(basename "$f")"
    if cmp -s "$f" "$b"; then echo "same      $(basename "$f")"; else echo "DIFFERENT $(basename "$f")"; status=1; fi
  done
  exit $status
fi
[ $# -eq 1 ] || { echo "usage: $0 OUT_DIR | --compare DIR_A DIR_B" >&2; exit 2; }
out=$1
root=$(cd "$(dirname "$0")/.." && pwd)
sfae=${SFAE:-$root/build/bin/sfae}
ict=$root/../shared/reference/ict-head/generic_neutral_mesh.obj
mkdir -p "$out"
"$sfae" export -o "$out/neutral.vtp"
"$sfae" export --expression joy,63 --set open_jaw=300 --set head_yaw=8000 -o "$out/joy_jaw_yaw.vtp"
"$sfae" export --expression disgust,63 -o "$out/disgust.ply"
"$sfae" export --viseme 1 -o "$out/viseme1.vtk"
"$sfae" export --lattice --set 3=400 -o "$out/lattice.vtp"
"$sfae" export --gltf "$out/face.glb" --expression anger,63
"$sfae" export --fap "$root/examples/fap/talk.fap" --frame 12 -o "$out/talk12.vtp"
"$sfae" export --fap "$root/examples/fap/smile.fap" --frame 20 -o "$out/smile20.ply"
if [ -f "$ict" ]; then
  "$sfae" export --model "$ict" --fp "$root/examples/models/ict-head.fp.json" --expression fear,63 -o "$out/ict_fear.vtp"
  "$sfae" export --model "$ict" --fp "$root/examples/models/ict-head.fp.json" --write-rig "$out/ict_rig.json" -o "$out/ict_neutral.vtp"
fi
xvfb-run -a -s "-noreset -screen 0 1280x1024x24" "$sfae" render --camera front --size 320x320 \
  --expression surprise,63 --out "$out/surprise.png"
