#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the engine's parsing and plugin
# layers and the tests that exercise them, then those tests under CTest. Any sanitizer
# report fails the run (halt_on_error, UBSan -fno-sanitize-recover via the options below).
#
# The subset (ZM_SANITIZE_TARGETS / ZM_SANITIZE_TESTS) is chosen to fit CI's time: it is
# what reads untrusted input (zm_io, zm_shape, zm_pluginhost) plus the base deformation
# model. See docs/reliability.md for the cost measured on a 2-core machine.
#
# Environment: ZM_ASAN_BUILD_DIR (default ./build-asan), ZM_JOBS (default: cores),
# ZM_SANITIZE_TARGETS, ZM_SANITIZE_TESTS (a ctest -R regular expression).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${ZM_ASAN_BUILD_DIR:-$ROOT/build-asan}"
JOBS="${ZM_JOBS:-$(nproc)}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}"
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"

TESTS_DEFAULT=(test_mesh_io test_mesh_malformed test_atomic_file test_mesh_limits test_shape_formats
               test_mesh_validation test_plugin_host test_base_deformation)
read -r -a TARGETS <<< "${ZM_SANITIZE_TARGETS:-${TESTS_DEFAULT[*]}}"
TEST_RE="${ZM_SANITIZE_TESTS:-^($(IFS='|'; echo "${TESTS_DEFAULT[*]}"))\$}"

gen=()
if command -v ninja >/dev/null 2>&1 && [ ! -f "$BUILD/Makefile" ]; then gen=(-G Ninja); fi
# -O1 -g1: line tables for the reports, half the compile time of -O2 -g.
cmake -S "$ROOT" -B "$BUILD" "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DZM_SANITIZE=ON -DZM_BUILD_GUI=OFF -DZM_BUILD_BENCHMARKS=OFF ${ZM_SANITIZE_CMAKE_ARGS:-}
start=$(date +%s)
cmake --build "$BUILD" -j "$JOBS" --target "${TARGETS[@]}"
echo "sanitize: built ${#TARGETS[@]} targets in $(( $(date +%s) - start )) s"

export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:abort_on_error=1:print_stacktrace=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$ROOT/packaging/lsan.supp:print_suppressions=0}"
start=$(date +%s)
ctest --test-dir "$BUILD" --output-on-failure -j "$JOBS" -R "$TEST_RE"
echo "sanitize: tests passed in $(( $(date +%s) - start )) s"
