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
  evermap_build "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DEVERMAP_SANITIZERS="address;undefined" -DEVERMAP_BENCHMARKS=OFF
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
