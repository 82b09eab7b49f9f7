#!/usr/bin/env bash
# The sanitizer step of CI (docs/robustness.md): an AddressSanitizer +
# UBSan build in build-asan/ (RelWithDebInfo at -O1, -DDRUM_SANITIZE=ON) of
# drum_kokkos and drum_robust_tests (the fuzz, scene, cli and io test files
# of drum_tests in one smaller executable, tests/fuzz/tests.cmake), then
# those tests (1 and 2 ranks), the bad-input and the full-disk scripts on
# the sanitized executable. Any ASan or UBSan report fails the step.
#   tests/sanitize.sh            build + run (after tests/run.sh has set up the machine)
#   DRUM_ASAN_BUILD_DIR          build folder (default: <repo>/build-asan)
#   DRUM_FUZZ_ITERATIONS         more fuzz inputs (default: the CI count of each test)
#
# Leak checking is off (detect_leaks=0): Open MPI and HDF5 keep allocations
# alive to the end of the process by design (MPI_Init's tables, HDF5's free
# lists), so LeakSanitizer reports them on every exit, whatever our code does.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DRUM_ASAN_BUILD_DIR:-$ROOT/build-asan}"
JOBS="${DRUM_JOBS:-$(nproc)}"
start=$(date +%s)

if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  mkdir -p "$BUILD"
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DDRUM_SANITIZE=ON >"$BUILD/configure.log" 2>&1 || { cat "$BUILD/configure.log" >&2; exit 1; }
fi
cmake --build "$BUILD" -j "$JOBS" --target drum_robust_tests drum_kokkos 2>&1 |
  grep -vE '^\[ *[0-9]+%\] (Building|Linking|Built)' || true
test "${PIPESTATUS[0]}" -eq 0
built=$(date +%s)

export ASAN_OPTIONS="detect_leaks=0:halt_on_error=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export OMPI_MCA_rmaps_base_oversubscribe=1
cd "$BUILD"
ctest --output-on-failure -j "$JOBS" -R '^(asan_readers|asan_io_np2|cli_bad_input|cli_full_disk)$'
end=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((end - built)) s" >&2
