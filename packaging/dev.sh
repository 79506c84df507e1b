#!/usr/bin/env bash
# The developer workflow in one place. The README's two commands are:
#   bash packaging/dev.sh demo   — set up, build the CLI and plugins only, run the main job on
#                                  the default library; says how long each step took
#   bash packaging/dev.sh test   — set up, build, run the whole test suite
# Other verbs: setup, build; sanitize (ASan+UBSan build of the parsing layers and their
# tests, packaging/sanitize.sh); fuzz [run|regress|build] [target...] (libFuzzer targets,
# packaging/fuzz.sh); reliability (both, as CI runs them); quality [args] (the design-quality
# suite of issue 14, tests/quality/design_quality_suite.cpp). Environment: ZM_BUILD_DIR (default ./build),
# ZM_JOBS (default: number of cores), ZM_CMAKE_ARGS (extra configure arguments).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${ZM_BUILD_DIR:-$ROOT/build}"
JOBS="${ZM_JOBS:-$(nproc)}"
OUT="${ZM_OUTPUT_DIR:-$ROOT/out}"
# ccache: relative paths and no working-directory hashing, so that clean checkouts in other
# folders (CI) reuse the cache of earlier builds on the same machine.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}"
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"

setup() { bash "$ROOT/packaging/setup.sh"; }

configure() {
  local gen=()
  if command -v ninja >/dev/null 2>&1 && [ ! -f "$BUILD/Makefile" ]; then gen=(-G Ninja); fi
  # shellcheck disable=SC2086
  cmake -S "$ROOT" -B "$BUILD" "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo ${ZM_CMAKE_ARGS:-}
}

build() {
  configure
  cmake --build "$BUILD" -j "$JOBS"
}

# `timed LABEL command...`: runs the command and says how long it took (issue 18: the demo
# reports each step's time).
timed() {
  local label=$1; shift
  local start=$SECONDS
  "$@"
  echo "demo: $label took $((SECONDS - start)) s"
}

build_demo() {
  # Only what the demo runs: the `zoomorph` CLI and the plugins it loads (its dependency
  # zm_plugins). The tests, the studio and the fuzz targets are built by `test`.
  configure
  cmake --build "$BUILD" --target zoomorph -j "$JOBS"
}

quality() {
  # Every default base x animal and the real pairs of tests/quality/pairs through
  # `zoomorph design`; the table goes to docs/quality-suite.md, the contact sheet to
  # docs/images/quality-contact-sheet.png, everything else (CSV, JSON, each pair's mesh,
  # report, picture and log; the prepared real shapes) to $BUILD/quality-suite. Arguments
  # are the suite's (--only base+animal,..., --defaults-only, --real-only, -- design options);
  # run at low priority so that other builds on the machine keep going.
  configure
  cmake --build "$BUILD" --target zoomorph design_quality_suite -j "$JOBS"
  nice -n 10 "$BUILD/bin/design_quality_suite" --out "$BUILD/quality-suite" \
      --markdown "$ROOT/docs/quality-suite.md" --sheet "$ROOT/docs/images/quality-contact-sheet.png" "$@"
}

run_tests() {
  # Tests run in parallel on the available cores; each test has its own timeout.
  ctest --test-dir "$BUILD" --output-on-failure -j "$JOBS"
}

demo() {
  mkdir -p "$OUT"
  # The main job: a horse chair from the embedded default library, as a mesh, a picture
  # rendered without a display, and a JSON report.
  "$BUILD/bin/zoomorph" design --base chair --animal horse -o "$OUT/horse-chair.ply" \
      --render "$OUT/horse-chair.png" --report "$OUT/horse-chair.json"
  echo "demo: wrote $OUT/horse-chair.ply, $OUT/horse-chair.png and $OUT/horse-chair.json"
}

case "${1:-}" in
  setup) setup ;;
  build) setup && build ;;
  test)  setup && build && run_tests ;;
  demo)  timed setup setup && timed configure+build build_demo && timed design demo ;;
  # CI, after test: the .deb and .tar.gz from $BUILD, installed into a scratch root and
  # checked (packaging/package-test.sh, docs/packaging.md)
  package-test) setup && build && bash "$ROOT/packaging/package-test.sh" "$BUILD" ;;
  sanitize) setup && bash "$ROOT/packaging/sanitize.sh" ;;
  fuzz)  shift; setup && bash "$ROOT/packaging/fuzz.sh" "$@" ;;
  reliability)  # CI: sanitizer tests, then every fuzz target over its seed corpus (deterministic;
                # ZM_FUZZ_MODE=run explores for ZM_FUZZ_SECONDS each, as `dev.sh fuzz` does)
    setup && bash "$ROOT/packaging/sanitize.sh" &&
      ZM_FUZZ_SECONDS="${ZM_FUZZ_SECONDS:-30}" bash "$ROOT/packaging/fuzz.sh" "${ZM_FUZZ_MODE:-regress}" ;;
  quality) shift; setup && quality "$@" ;;
  *) echo "usage: bash packaging/dev.sh setup|build|test|demo|sanitize|fuzz|reliability|quality" >&2; exit 2 ;;
esac
