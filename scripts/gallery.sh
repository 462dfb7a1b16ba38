#!/usr/bin/env bash
# Regenerates the README's pictures in examples/gallery/ (face, deformations, effects, viewer),
# under Xvfb. Run after changing the face or the calibration, then look at every picture.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=examples/gallery
# Pictures in a grid, one PNG: grid OUT COLUMNS IN... (rows top to bottom, each left to right).
grid() {
  /usr/bin/python3 - "$@" <<'PY'
import sys
import vtk
out, columns, names = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
rows = vtk.vtkImageAppend()
rows.SetAppendAxis(1)
# vtkImageAppend stacks along +y, and VTK's first row is the bottom one: the last row goes first.
for r in reversed(range(0, len(names), columns)):
    row = vtk.vtkImageAppend()
    row.SetAppendAxis(0)
    for name in names[r:r + columns]:
        reader = vtk.vtkPNGReader()
        reader.SetFileName(name)
        reader.Update()
        row.AddInputData(reader.GetOutput())
    row.Update()
    rows.AddInputData(row.GetOutput())
rows.Update()
writer = vtk.vtkPNGWriter()
writer.SetFileName(out)
writer.SetInputConnection(rows.GetOutputPort())
writer.Write()
PY
}
# Two pictures side by side in one PNG: side_by_side LEFT RIGHT OUT.
side_by_side() { grid "$3" 2 "$1" "$2"; }
x() { xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$@"; }
# The picture tests write into SFAE_GALLERY_DIR when it is set.
SFAE_GALLERY_DIR="$(pwd)/$out" x build/bin/sfae_gui_tests \
  --gtest_filter='FaceGallery.*:DeformPictures.*:FxPictures.*'
sfae=build/bin/sfae
x $sfae view --screenshot $out/viewer_weights.png --overlay ellipsoids,weights --select-fap 53 --set 53=200
x $sfae view --screenshot $out/viewer_areas.png --overlay areas,ellipsoids,group --select-fap 31 --page 4
x $sfae view --screenshot $out/viewer_feature_points.png --overlay fps --camera three-quarter --page 8
x $sfae view --screenshot $out/viewer_help.png --help-overlay --expression joy,40 --page 1
# The fear frame of a real stream on the built-in face and, when ../shared/reference is there, on
# the ICT-FaceKit head beside it (examples/docs/deformation.md, "Lips and jaw").
fear=(--set open_jaw=713 --set raise_b_midlip=-866 --set raise_b_lip_lm=-870 --set raise_b_lip_rm=-870
      --set raise_b_midlip_o=-870 --set raise_b_lip_lm_o=-870 --set raise_b_lip_rm_o=-870)
ict=../shared/reference/ict-head/generic_neutral_mesh.obj
if [ -f "$ict" ]; then
  tmp=$(mktemp -d)
  x $sfae render "${fear[@]}" --camera front --size 500x500 --out "$tmp/a.png"
  x $sfae render --model "$ict" --fp examples/models/ict-head.fp.json "${fear[@]}" \
    --camera front --size 500x500 --out "$tmp/b.png" 2>/dev/null
  side_by_side "$tmp/a.png" "$tmp/b.png" "$out/fear_frame_builtin_and_ict.png"
  # A nod to the head_pitch limit (34 degrees), from the side: the whole face turns, the throat
  # bends (examples/docs/folds.md: the head used to end at the height of 7.1).
  x $sfae render --set head_pitch=60000 --camera side --size 500x500 --out "$tmp/c.png"
  x $sfae render --model "$ict" --fp examples/models/ict-head.fp.json --set head_pitch=60000 \
    --camera side --size 500x500 --out "$tmp/d.png" 2>/dev/null
  side_by_side "$tmp/c.png" "$tmp/d.png" "$out/nod_builtin_and_ict.png"
  # A sheet of the built-in face above the ICT head, a column per item: heads_sheet OUT ARGS_OF
  # ITEM...; ARGS_OF prints an item's render options, one per line.
  heads_sheet() {
    local out=$1 args_of=$2 files=() extra args
    shift 2
    for model in builtin ict; do
      for item in "$@"; do
        mapfile -t extra < <("$args_of" "$item")
        args=(--camera front --size 300x300 --out "$tmp/$model-$item.png" "${extra[@]}")
        [ "$model" = ict ] && args+=(--model "$ict" --fp examples/models/ict-head.fp.json)
        x $sfae render "${args[@]}" 2>/dev/null
        files+=("$tmp/$model-$item.png")
      done
    done
    grid "$out" "$#" "${files[@]}"
  }
  expression_args() { [ "$1" = neutral ] || printf '%s\n' --expression "$1,63"; }
  arkit_args() { printf '%s\n' --shape "arkit:$1=1"; }
  # Neutral and the six expressions at intensity 63, as sfae render draws them (every effect on;
  # README, "Does the face read?"), and ARKit shapes at weight 1 (README, "Face standards").
  heads_sheet "$out/expressions_builtin_and_ict.png" expression_args \
    neutral joy sadness anger fear disgust surprise
  heads_sheet "$out/arkit_builtin_and_ict.png" arkit_args \
    eyeBlinkLeft mouthSmileLeft jawOpen mouthPucker browInnerUp noseSneerLeft tongueOut
  # A spoken phrase (sfae speak, lips only), a column per phoneme at its middle frame, the
  # built-in face above the ICT head (README, "Speech").
  speech_strip() {
    local out=$1 text=$2 frames=() files=()
    $sfae speak "$text" --still --out "$tmp/talk.fap" --phonemes "$tmp/talk.txt" >/dev/null
    mapfile -t frames < <(awk '!/^#/ && $3 != "_" { printf "%d\n", ($1 + $2) / 2 * 25 + 0.5 }' "$tmp/talk.txt")
    for model in builtin ict; do
      for k in "${frames[@]}"; do
        args=(--fap "$tmp/talk.fap" --frames "$k" --camera closeup --size 200x200 --out "$tmp/f")
        [ "$model" = ict ] && args+=(--model "$ict" --fp examples/models/ict-head.fp.json)
        rm -rf "$tmp/f" && x $sfae render "${args[@]}" 2>/dev/null >/dev/null
        mv "$tmp"/f/*.png "$tmp/$model-$k.png"
        files+=("$tmp/$model-$k.png")
      done
    done
    grid "$out" "${#frames[@]}" "${files[@]}"
  }
  speech_strip "$out/speech_bob_bought_a_map.png" "Bob bought a map."
  rm -rf "$tmp"
fi
echo "gallery: pictures in $out"
