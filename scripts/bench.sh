#!/usr/bin/env bash
# Builds SFAE (scripts/setup.sh), runs every benchmark and prints one markdown table (figure,
# SFAE, baseline, ratio, goal, met?) with the machine line. Each figure and its baselines run in
# the same process with interleaved repetitions, so their ratio holds on a noisy machine.
#   scripts/bench.sh                  full run (a few minutes)
#   scripts/bench.sh --quick          short run (fewer repetitions): a rough table
#   scripts/bench.sh --update-readme  also writes the table into README.md's "## Performance"
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0 readme=0
for a in "$@"; do
  case "$a" in
    --quick) quick=1 ;;
    --update-readme) readme=1 ;;
    *) echo "bench.sh: unknown option $a (expected --quick, --update-readme)" >&2; exit 2 ;;
  esac
done

build=${SFAE_BUILD_DIR:-build}
SFAE_BUILD_DIR=$build scripts/setup.sh >/dev/null
bin=$build/bin
out=$build/bench
mkdir -p "$out"
cp /proc/loadavg "$out/loadavg.txt"

reps=9 min_time=0.2 drags=5 runs=3
if [ $quick -eq 1 ]; then reps=3 min_time=0.05 drags=3 runs=1; fi
gbench() {
  local name=$1
  echo "bench.sh: $name" >&2
  "$bin/sfae_bench_$name" --benchmark_repetitions=$reps --benchmark_enable_random_interleaving=true \
    --benchmark_report_aggregates_only=true --benchmark_min_time=$min_time \
    --benchmark_min_warmup_time=0.1 --benchmark_out="$out/$name.json" \
    --benchmark_out_format=json >"$out/$name.txt"
}
gbench deform
gbench frame
gbench scale
gbench speech

xvfb=(xvfb-run -a -s "-screen 0 1280x1024x24 -noreset")
echo "bench.sh: interactive" >&2
"${xvfb[@]}" "$bin/sfae_bench_interactive" --drags $drags --moves 60 --json "$out/interactive.json" >&2
echo "bench.sh: batch" >&2
"${xvfb[@]}" "$bin/sfae_bench_batch" --sfae "$bin/sfae" --runs $runs --work "$out/batch" \
  --json "$out/batch.json" >&2
echo "bench.sh: live" >&2
"${xvfb[@]}" /usr/bin/python3 tests/bench/bench_live.py "$bin/sfae" --seconds $((runs * 3)) \
  --json "$out/live.json" >&2

args=("$out")
[ $readme -eq 1 ] && args+=(--readme README.md)
/usr/bin/python3 tests/bench/bench_table.py "${args[@]}" | tee "$out/table.md"
