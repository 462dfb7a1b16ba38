#!/usr/bin/env bash
# Installs what SFAE needs from Debian 12 packages (only what is missing), then configures and
# builds in ./build (Release, both cores). Idempotent: a second run with nothing changed takes a
# few seconds. The one place in the project that installs anything.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkgconf git
  libvtk9-dev python3-vtk9 python3-numpy python3-jsonschema
  libopenimageio-dev libpng-dev libglm-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth x11-utils libx11-dev
  libtinygltf-dev chromium
  libespeak-ng-dev espeak-ng-data ffmpeg libsdl2-dev
  libboost-dev python3-websockets
  clang-14 libclang-rt-14-dev llvm-14 util-linux
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Node.js and npm for the glTF validator and the expression judge: Debian's, unless the machine
# has them already (a newer Node.js from elsewhere is left alone).
if ! command -v npm >/dev/null || ! command -v node >/dev/null; then
  echo "setup: installing nodejs npm"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends nodejs npm
fi

# The glTF validator (Khronos, from the npm registry) for the export tests, in a project-local
# folder. Optional: without npm (or offline) the validation test is skipped, the rest still runs.
validator_dir=.tools/gltf-validator
validator_version=2.0.0-dev.3.10
if [ ! -f "$validator_dir/node_modules/gltf-validator/package.json" ] && command -v npm >/dev/null; then
  echo "setup: installing gltf-validator $validator_version into $validator_dir"
  mkdir -p "$validator_dir"
  npm install --no-audit --no-fund --silent --prefix "$validator_dir" \
    "gltf-validator@$validator_version" || echo "setup: gltf-validator not installed (the validation test will be skipped)"
fi

# The expression judge of tests/judge (face-api's detector and FER model on TensorFlow.js's WASM
# backend: no native add-on, the weights ship in the package), pinned, in a project-local folder.
judge_dir=.tools/face-api
if [ ! -f "$judge_dir/node_modules/@vladmandic/face-api/package.json" ] && command -v npm >/dev/null; then
  echo "setup: installing the expression judge (@vladmandic/face-api) into $judge_dir"
  mkdir -p "$judge_dir"
  npm install --no-audit --no-fund --silent --prefix "$judge_dir" \
    @vladmandic/face-api@1.7.15 @tensorflow/tfjs@4.22.0 @tensorflow/tfjs-backend-wasm@4.22.0 \
    pngjs@7.0.0 || echo "setup: face-api not installed (the expression judge test will be skipped)"
fi

# three.js, for the test that loads SFAE's glTF in a real browser (Debian's chromium) and for
# examples/web/morphs.html, pinned, in a project-local folder.
three_dir=.tools/three
three_version=0.170.0
if [ ! -f "$three_dir/node_modules/three/package.json" ] && command -v npm >/dev/null; then
  echo "setup: installing three.js $three_version into $three_dir"
  mkdir -p "$three_dir"
  npm install --no-audit --no-fund --silent --prefix "$three_dir" "three@$three_version" ||
    echo "setup: three.js not installed (the browser test will be skipped)"
fi

build=${SFAE_BUILD_DIR:-build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 \
    ${SFAE_CMAKE_ARGS:-}
fi
cmake --build "$build" -j "$(nproc)"
