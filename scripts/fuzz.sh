#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz (built by scripts/sanitize.sh in build-asan, with
# AddressSanitizer, UndefinedBehaviorSanitizer and leak detection).
#
#   scripts/fuzz.sh --ci              every target for SFAE_FUZZ_SECONDS (default 60) seconds,
#                                     as many at once as there are cores; fails on any crash,
#                                     leak, hang (an input taking over 10 s) or sanitizer report
#   scripts/fuzz.sh --long [RUNS]     every target until RUNS executions (default 10,000,000) or
#                                     SFAE_FUZZ_SECONDS (default 3600), whichever comes first
#   scripts/fuzz.sh TARGET [ARGS...]  one target (e.g. fuzz_fap_reader) with libFuzzer ARGS
#   SFAE_FUZZ_JOBS (default: the cores) targets run at once; SFAE_FUZZ_WORK moves corpora and logs;
#   SFAE_FUZZ_TARGETS picks targets and their order
#
# Seeds come from tests/fuzz/corpus/<target> (committed, never written to); what the fuzzer finds
# goes to build-asan/fuzz/corpus/<target>, crashing inputs to build-asan/fuzz/artifacts/. Each run
# ends with a line per target: executions, seconds, result. A crash found becomes a regression:
# the artifact goes into the target's seed corpus as regression_<what>.<ext> (so every run
# replays it) and a test of the fixed behaviour into tests/unit/test_fuzz_regressions.cpp.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${SFAE_ASAN_BUILD_DIR:-build-asan}
targets=(fuzz_fap_reader fuzz_json_parse
  fuzz_face_json fuzz_face_build fuzz_influence_json fuzz_rigid_json fuzz_visemes_json
  fuzz_expressions_json fuzz_furrows_json fuzz_wrinkles_json fuzz_auxiliary_json fuzz_lattice_json
  fuzz_arkit_json fuzz_oculus_visemes_json fuzz_capture_csv fuzz_phonemes_json fuzz_speech_json
  fuzz_mbrola_pho fuzz_rhubarb_json fuzz_rhubarb_tsv fuzz_phoneme_list fuzz_wav
  fuzz_live_message
  fuzz_model_vtp fuzz_model_vtk fuzz_head_mesh fuzz_obj_reader fuzz_feature_points_json)
# SFAE_FUZZ_TARGETS="a b ...": these targets only, in this order.
[ -n "${SFAE_FUZZ_TARGETS:-}" ] && read -r -a targets <<<"$SFAE_FUZZ_TARGETS"

mode=one
case "${1:-}" in
  --ci) mode=ci; seconds=${SFAE_FUZZ_SECONDS:-60}; runs=0 ;;
  --long) mode=long; seconds=${SFAE_FUZZ_SECONDS:-3600}; runs=${2:-10000000} ;;
  ""|-h|--help) awk 'NR > 1 && /^#/ { print } /^set /{ exit }' "$0"; exit 0 ;;
esac

[ -x "$build/bin/fuzz_fap_reader" ] || scripts/sanitize.sh --build

# A reader may ask for a huge buffer when a file claims 10^12 points: like malloc without ASan,
# the allocation fails and VTK reports it (allocator_may_return_null, and libFuzzer's malloc
# limit set out of the way); memory really used is still capped by -rss_limit_mb.
# max_allocation_size_mb plays the part of the address-space cap the model reader's child gets
# outside the sanitizers (sfaeMeshIO.cpp): a claimed 10^9 points fails to allocate at once.
# symbolize=0: VTK's readers crash in the model reader's child process on some inputs (that is
# caught, see sfaeMeshIO.cpp), and symbolizing each such report took a second. To see a real
# crash with names: build-asan/bin/TARGET ARTIFACT with ASAN_OPTIONS=symbolize=1.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:allocator_may_return_null=1:max_allocation_size_mb=1024:symbolize=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tests/reliability/lsan.supp:print_suppressions=0"
export ASAN_SYMBOLIZER_PATH=$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)
export SFAE_DATA_DIR="$root/data"
# The model reader's child process gives up after this many seconds (default 60): well inside
# libFuzzer's 10 s hang limit, so a VTK reader that spins is the reader's error, not a hang.
export SFAE_MODEL_READ_TIMEOUT=1
# SFAE_FUZZ_WORK: another place for corpora, logs and artifacts (a long campaign beside CI runs).
work=${SFAE_FUZZ_WORK:-$root/$build/fuzz}
mkdir -p "$work/artifacts" "$work/logs"

# Inputs are cut at max_len: models need room for a few hundred vertices; a data file's format
# gets twice the size of the project's own file (at least 4 KiB), room for every section with
# longer values, without spending the run on parsing inputs many times longer than any real file
# (libFuzzer's executions per second fall as its inputs grow toward the limit).
# The project's data file a target reads (fuzz_face_build builds from face.json).
data_file_of() {
  case "$1" in
    fuzz_face_build) echo "$root/data/face.json" ;;
    fuzz_oculus_visemes_json) echo "$root/data/oculus-visemes.json" ;;
    *) echo "$root/data/$(echo "$1" | sed 's/^fuzz_//; s/_json$//').json" ;;
  esac
}
max_len_of() {
  case "$1" in
    fuzz_model_* | fuzz_head_mesh) echo 65536 ;;
    fuzz_fap_reader | fuzz_obj_reader | fuzz_feature_points_json | fuzz_rhubarb_json) echo 16384 ;;
    fuzz_*_json | fuzz_face_build)
      local size
      size=$(stat -c %s "$(data_file_of "$1")")
      echo $(((2 * size + 1023) / 1024 * 1024 > 4096 ? (2 * size + 1023) / 1024 * 1024 : 4096)) ;;
    *) echo 16384 ;;
  esac
}
dict_of() {
  case "$1" in
    fuzz_fap_reader) echo "$root/tests/fuzz/dict/fap.dict" ;;
    fuzz_model_vtp) echo "$root/tests/fuzz/dict/vtp.dict" ;;
    fuzz_model_vtk) echo "$root/tests/fuzz/dict/vtk.dict" ;;
    fuzz_head_mesh) echo "$root/tests/fuzz/dict/head.dict" ;;
    fuzz_obj_reader) echo "$root/tests/fuzz/dict/obj.dict" ;;
    fuzz_mbrola_pho) echo "$root/tests/fuzz/dict/pho.dict" ;;
    fuzz_rhubarb_json) echo "$root/tests/fuzz/dict/rhubarb_json.dict" ;;
    fuzz_rhubarb_tsv) echo "$root/tests/fuzz/dict/rhubarb_tsv.dict" ;;
    fuzz_phoneme_list) echo "$root/tests/fuzz/dict/phonemes.dict" ;;
    fuzz_wav) echo "$root/tests/fuzz/dict/wav.dict" ;;
    *) echo "$root/tests/fuzz/dict/json.dict" ;;
  esac
}

# run_target NAME SECONDS RUNS [extra libFuzzer args]: prints "NAME RUNS SECONDS ok|FAILED".
run_target() {
  local t=$1 secs=$2 n=$3
  shift 3
  local corpus="$work/corpus/$t" log="$work/logs/$t.log"
  mkdir -p "$corpus"
  # The current data file is a seed too (the committed copy may be older).
  case "$t" in
    fuzz_feature_points_json | fuzz_rhubarb_json) ;;
    fuzz_*_json | fuzz_face_build) cp "$(data_file_of "$t")" "$corpus/current.json" ;;
  esac
  local start=$SECONDS status=0
  "$root/$build/bin/$t" "$corpus" "$root/tests/fuzz/corpus/$t" \
    -max_total_time="$secs" -runs="${n:--1}" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1048576 \
    -max_len="$(max_len_of "$t")" -dict="$(dict_of "$t")" -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/$t-" "$@" >"$log" 2>&1 || status=$?
  local done_runs
  done_runs=$(grep -o 'Done [0-9]* runs' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
  if [ "$status" -eq 0 ]; then
    echo "$t: $done_runs executions in $((SECONDS - start)) s: ok"
  else
    echo "$t: FAILED after $((SECONDS - start)) s (exit $status); log $log:"
    grep -E 'ERROR|SUMMARY|Test unit written|==[0-9]+==' "$log" | head -20 | sed 's/^/    /'
    return 1
  fi
}
export -f run_target data_file_of max_len_of dict_of
export root build work

if [ "$mode" = one ]; then
  t=$1
  shift
  run_target "$t" "${SFAE_FUZZ_SECONDS:-60}" -1 "$@"
  exit
fi

[ "$runs" -gt 0 ] || runs=-1
printf '%s\n' "${targets[@]}" |
  xargs -P "${SFAE_FUZZ_JOBS:-$(nproc)}" -I{} bash -c "run_target {} $seconds $runs" | tee "$work/summary-$mode.txt"
! grep -q FAILED "$work/summary-$mode.txt"
