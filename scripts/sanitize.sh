#!/usr/bin/env bash
# The sanitizer build: SFAE compiled by clang with AddressSanitizer and UndefinedBehaviorSanitizer
# (every undefined-behaviour report ends the process), in its own build directory (build-asan),
# then the whole test suite run in it: unit tests, command-line tests and, under Xvfb, the
# rendering tests. The same build carries libFuzzer coverage and the fuzz targets, which
# scripts/fuzz.sh runs, so CI compiles SFAE twice, not three times.
#
#   scripts/sanitize.sh            configure (first time), build, run ctest
#   scripts/sanitize.sh --build    configure and build only
#   scripts/sanitize.sh -R Fap     extra arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${SFAE_ASAN_BUILD_DIR:-build-asan}

if [ ! -f "$build/CMakeCache.txt" ]; then
  # -O1 and line tables: fast enough to run the suite, and reports name file and line.
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Sanitize \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_C_FLAGS_SANITIZE="-O1 -gline-tables-only" \
    -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -gline-tables-only" \
    -DSFAE_SANITIZE=ON -DSFAE_BUILD_FUZZERS=ON -DSFAE_BUILD_BENCHMARKS=OFF \
    -DSFAE_WRAP_PYTHON=OFF \
    -DPython3_EXECUTABLE=/usr/bin/python3
fi
cmake --build "$build" -j "$(nproc)"
[ "${1:-}" = "--build" ] && exit 0

# The options travel to every process the tests start (sfae, xvfb-run's clients).
# allocator_may_return_null: a huge allocation fails as it does without ASan (VTK's readers
# report "Unable to allocate" for a file claiming 10^12 points), instead of ASan aborting.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Leaks inside the system's GL, X and font libraries are not ours; the file says which and why.
export LSAN_OPTIONS="suppressions=$root/tests/reliability/lsan.supp:print_suppressions=0"
# Mesa's driver is dlopen()ed by GLX and dlclose()d when the context goes: what it still holds
# then looks leaked, from an "<unknown module>" no suppression can name. Preloaded, the driver
# stays mapped and its allocations stay reachable. (The Python tests are not built here: the
# interpreter cannot load ASan-instrumented modules.)
for dri in /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so /usr/lib/*/dri/swrast_dri.so; do
  if [ -f "$dri" ]; then
    export LD_PRELOAD="$dri${LD_PRELOAD:+:$LD_PRELOAD}"
    break
  fi
done
export ASAN_SYMBOLIZER_PATH=$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)
# Each soak frame costs several times as much under ASan: 10,000 frames still show a leak.
export SFAE_SOAK_FRAMES=${SFAE_SOAK_FRAMES:-10000}
cd "$build"
ctest --output-on-failure -j "$(nproc)" "$@"
