#!/usr/bin/env bash
# ctest bench_smoke: every benchmark binary once, briefly (so they build and run, not to time
# anything). Arguments: the directory of the binaries, the sfae executable, a scratch directory.
set -euo pipefail
bin=$1 sfae=$2 work=$3
mkdir -p "$work"
for b in deform frame scale speech; do
  "$bin/sfae_bench_$b" --benchmark_min_time=0.0001 --benchmark_min_warmup_time=0
done
"$bin/sfae_bench_interactive" --quick
"$bin/sfae_bench_batch" --quick --sfae "$sfae" --work "$work"
