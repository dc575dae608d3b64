#!/usr/bin/env bash
# Sets up what is missing, builds, and runs the whole test suite with ctest.
#   scripts/test.sh             release build in build/ (benchmarks built too)
#   scripts/test.sh --sanitize  the same under AddressSanitizer + UBSan, in build-asan/
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

mode=normal
for arg in "$@"; do
  case "$arg" in
    --sanitize) mode=sanitize ;;
    -h|--help) sed -n '2,4p' "$0"; exit 0 ;;
    *) echo "unknown argument: $arg" >&2; exit 2 ;;
  esac
done

evermap_setup
start=$(date +%s)
if [ "$mode" = sanitize ]; then
  dir="$EVERMAP_ROOT/build-asan"
  # -O1 with line tables only: half the compile time of -O2 -g, the usual
  # optimisation level for ASan, and stack traces still name file and line.
  evermap_build "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DEVERMAP_SANITIZERS="address;undefined" -DEVERMAP_BENCHMARKS=OFF
  # Long simulator runs (ctest label "long") take their shorter variant here;
  # every one still runs and checks its result (tests/support/test_scale.h).
  export EVERMAP_TEST_SCALE=short
  # MRPT (not instrumented) keeps singletons alive at exit; leak checks stay on
  # for evermap's own code through the suppressions file.
  export LSAN_OPTIONS="suppressions=$EVERMAP_ROOT/scripts/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
else
  dir="$EVERMAP_ROOT/build"
  evermap_build "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
built=$(date +%s)
log "running tests ($mode)"
ctest --test-dir "$dir" -j "$EVERMAP_JOBS" --output-on-failure --no-tests=error
log "$mode: build $((built - start)) s, tests $(( $(date +%s) - built )) s"
