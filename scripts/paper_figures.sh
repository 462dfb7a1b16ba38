#!/usr/bin/env bash
# Renders the seed paper's demonstrations (Pasquariello & Pelachaud 2002, Figs. 16-35) with SFAE's
# own filters under Gouraud shading into examples/gallery/paper/, each at null, medium and maximum
# intensity: on the flat test lattice (--lattice, data/lattice.json) the area of influence, the
# furrow and bulge of eq. 2 and a bulge with wrinkles; on the built-in face the frontalis and the
# corrugator. examples/docs/deformation.md, "The paper's demonstrations", shows them in the paper's order.
set -euo pipefail
cd "$(dirname "$0")/.."
[ "${SFAE_SKIP_SETUP:-0}" = 1 ] || scripts/setup.sh
out=examples/gallery/paper
mkdir -p "$out"
sfae=build/bin/sfae
x() { xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"; }
shot() { # NAME CAMERA ARGS... : one 480x480 Gouraud picture
  local name=$1 camera=$2
  shift 2
  x $sfae render --shading gouraud --size 480x480 --camera "$camera" "$@" --out "$out/$name.png" \
    >/dev/null
  echo "paper_figures.sh: $out/$name.png"
}
level=(null medium max)

# Figs. 16-18: the area of influence of one FAP on the lattice (2.3 pushed out by push_b_lip,
# 1 cm at the maximum), with the weight W(d) W'k shown in colour beside it.
for i in 0 1 2; do
  v=$((i * 512))
  shot "fig16-18_influence_${level[$i]}" three-quarter --lattice --set push_b_lip=$v
  shot "fig16-18_influence_weights_${level[$i]}" three-quarter --lattice --set push_b_lip=$v \
    --overlay weights,ellipsoids --select-fap 16
done
# Figs. 21-23: the furrow line and the bulge of eq. 2 (8.3 pushed up towards the line by
# raise_l_cornerlip_o, 1 cm at the maximum), wrinkles off.
for i in 0 1 2; do
  v=$((i * 500))
  shot "fig21-23_furrow_${level[$i]}" closeup --lattice --no-wrinkles --set raise_l_cornerlip_o=$v
done
# Figs. 25-27: the same bulge with wrinkles on it (normals only, two periodic functions).
for i in 0 1 2; do
  v=$((i * 500))
  shot "fig25-27_bulge_wrinkles_${level[$i]}" closeup --lattice --set raise_l_cornerlip_o=$v
done
# Figs. 30-32: the frontalis on the face: the left brow raised (FAPs 31, 33, 35) up to its
# anatomical limit (influence.json).
for i in 0 1 2; do
  v=$((i * 225))
  shot "fig30-32_frontalis_${level[$i]}" forehead --set raise_l_i_eyebrow=$v \
    --set raise_l_m_eyebrow=$v --set raise_l_o_eyebrow=$v
done
# Figs. 33-35: the corrugator: the left brow squeezed towards the midline (FAP 37), to its limit.
for i in 0 1 2; do
  v=$((i * 40))
  shot "fig33-35_corrugator_${level[$i]}" forehead --set squeeze_l_eyebrow=$v
done
