#!/usr/bin/env bash
# Builds phasecast_io_tests with AddressSanitizer + UBSan (-DPHASECAST_SANITIZE=ON) in
# build-asan/ and runs the readers on the generated broken-file corpus and the format round
# trips. Any memory error, leak or undefined behaviour fails the run.
#   FILTER  gtest filter (default: the corpus, round trips, transforms, PLUS)   JOBS (default 2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-asan}
jobs=${JOBS:-2}
filter=${FILTER:-'BadInput*:GeometryRoundTrip*:ItkTransform*:MatrixFile*:PhaseTransformList*:FramePhases*:PlusSequence*:Describe*:NiftiConventions*:TrailingData*:NrrdSequence*:DicomMultiFrame*'}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHASECAST_SANITIZE=ON -DPHASECAST_BUILD_TESTS=ON \
  >"$build.configure.log"
ninja -C "$build" -j"$jobs" phasecast_io_tests
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0:max_allocation_size_mb=4096}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
"$build/tests/io/phasecast_io_tests" --gtest_filter="$filter"
