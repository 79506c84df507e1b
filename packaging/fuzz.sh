#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz/ (Clang, ASan + UBSan, parsers instrumented
# for coverage) in their own build folder and runs each for a bounded time.
#
#   bash packaging/fuzz.sh [run]         build, then fuzz every target ZM_FUZZ_SECONDS each
#   bash packaging/fuzz.sh regress       build, then run every target once over its seed corpus
#   bash packaging/fuzz.sh build         build only
#   bash packaging/fuzz.sh run off ply   only these targets (names without the fuzz_ prefix)
#
# Environment: ZM_FUZZ_BUILD_DIR (default ./build-fuzz), ZM_FUZZ_SECONDS (default 60),
# ZM_JOBS (build jobs, default: cores), ZM_FUZZ_CC / ZM_FUZZ_CXX (default clang/clang++).
# Crashes, hangs (> 10 s for one input) and out-of-memory (> 2 GB) are written to
# BUILD/artifacts/<target>/ and fail the run; turn each into a regression input in
# tests/fuzz/corpus/<target>/ once fixed. Inputs found to add coverage accumulate in
# BUILD/corpus/<target>/ (never in the source tree). A summary with the executions per
# target is written to BUILD/fuzz-summary.txt.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${ZM_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
JOBS="${ZM_JOBS:-$(nproc)}"
SECONDS_EACH="${ZM_FUZZ_SECONDS:-60}"
SEEDS="$ROOT/tests/fuzz/corpus"
ALL=(off obj ply stl gltf seg tgf dmat shape_json configuration plugin_manifest project)
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}"
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"

mode="${1:-run}"
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${ALL[@]}")
case "$mode" in run|regress|build) ;; *) echo "usage: bash packaging/fuzz.sh [run|regress|build] [target...]" >&2; exit 2 ;; esac

CXX_BIN="${ZM_FUZZ_CXX:-clang++}"
CC_BIN="${ZM_FUZZ_CC:-clang}"
if ! command -v "$CXX_BIN" >/dev/null 2>&1; then
  echo "fuzz: $CXX_BIN not found; run packaging/setup.sh (installs clang and libclang-rt-14-dev)" >&2
  exit 1
fi

build() {
  local gen=() san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  if command -v ninja >/dev/null 2>&1 && [ ! -f "$BUILD/Makefile" ]; then gen=(-G Ninja); fi
  cmake -S "$ROOT" -B "$BUILD" "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER="$CC_BIN" -DCMAKE_CXX_COMPILER="$CXX_BIN" \
    -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DZM_FUZZ=ON -DZM_BUILD_GUI=OFF -DZM_BUILD_BENCHMARKS=OFF >/dev/null
  local t0; t0=$(date +%s)
  cmake --build "$BUILD" -j "$JOBS" --target "${targets[@]/#/fuzz_}"
  echo "fuzz: built ${#targets[@]} targets in $(( $(date +%s) - t0 )) s"
}

build
[ "$mode" = build ] && exit 0

export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:abort_on_error=1:print_stacktrace=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$ROOT/tests/fuzz/lsan.supp:print_suppressions=0}"
summary="$BUILD/fuzz-summary.txt"
: > "$summary"
failed=()
for t in "${targets[@]}"; do
  exe="$BUILD/bin/fuzz_$t"
  work="$BUILD/fuzz-run/$t"; mkdir -p "$work" "$BUILD/corpus/$t" "$BUILD/artifacts/$t"
  # A fixed seed (ZM_FUZZ_SEED, default 1) so that a CI failure can be replayed.
  opts=(-timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=16384 -print_final_stats=1
        "-seed=${ZM_FUZZ_SEED:-1}" "-artifact_prefix=$BUILD/artifacts/$t/")
  case "$t" in shape_json|configuration|plugin_manifest|project) opts+=("-dict=$ROOT/tests/fuzz/json.dict") ;; esac
  log="$BUILD/fuzz-run/$t.log"
  t0=$(date +%s)
  set +e
  if [ "$mode" = regress ]; then
    # Each seed once (libFuzzer runs the files given as arguments and exits).
    ( cd "$work" && "$exe" "${opts[@]}" "$SEEDS/$t"/* ) >"$log" 2>&1
  else
    ( cd "$work" && "$exe" "${opts[@]}" -max_total_time="$SECONDS_EACH" "$BUILD/corpus/$t" "$SEEDS/$t" ) >"$log" 2>&1
  fi
  rc=$?
  set -e
  secs=$(( $(date +%s) - t0 ))
  if [ "$mode" = regress ]; then
    execs=$(grep -c "^Running: " "$log" || true)
  else
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  fi
  corpus=$(find "$BUILD/corpus/$t" -type f | wc -l)
  if [ $rc -eq 0 ]; then result=ok; else result="FAILED (rc $rc, see $log)"; failed+=("$t"); tail -40 "$log" >&2; fi
  printf '%-22s %12s execs %5s s  corpus %5s  %s\n' "fuzz_$t" "${execs:-?}" "$secs" "$corpus" "$result" | tee -a "$summary"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in: ${failed[*]} (inputs in $BUILD/artifacts/)" >&2
  exit 1
fi
echo "fuzz: all ${#targets[@]} targets clean ($mode); summary in $summary"
