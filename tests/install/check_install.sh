#!/bin/sh
# cmake --install of the build tree BUILD into a fresh prefix, then a downstream project that says
# find_package(SFAE) (tests/install/downstream) configured, built and run against it, with the
# source tree's data hidden: the installed tree must stand on its own.
# usage: check_install.sh BUILD_DIR WORK_DIR
set -eu
build=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
for f in lib/cmake/sfae/SFAEConfig.cmake include/sfae/vtkSFAEFapDeformFilter.h \
  include/sfae/sfaeFapFrame.h share/sfae/data/face.json bin/sfae; do
  [ -e "$work/prefix/$f" ] || { echo "check_install: the install lacks $f" >&2; exit 1; }
done
# Private headers stay private.
if [ -e "$work/prefix/include/sfae/sfaeRigModel.h" ]; then
  echo "check_install: a private header (sfaeRigModel.h) was installed" >&2
  exit 1
fi
cmake -S "$here/downstream" -B "$work/downstream" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release ${SFAE_DOWNSTREAM_CC:+-DCMAKE_C_COMPILER="$SFAE_DOWNSTREAM_CC"} \
  ${SFAE_DOWNSTREAM_CXX:+-DCMAKE_CXX_COMPILER="$SFAE_DOWNSTREAM_CXX"} -DCMAKE_CXX_FLAGS="${SFAE_DOWNSTREAM_FLAGS:-}" \
  -DCMAKE_EXE_LINKER_FLAGS="${SFAE_DOWNSTREAM_FLAGS:-}" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log" >&2; exit 1; }
cmake --build "$work/downstream" >"$work/build.log" 2>&1 || { cat "$work/build.log" >&2; exit 1; }
SFAE_DATA_DIR="$work/prefix/share/sfae/data" "$work/downstream/upper_lip_check"
# The installed sfae finds its plugin and its data (share/sfae/data) without the source tree's.
SFAE_DATA_DIR="$work/prefix/share/sfae/data" "$work/prefix/bin/sfae" export -o "$work/neutral.vtp"
