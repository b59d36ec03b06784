#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UBSan (-DPHASECAST_SANITIZE=ON) in build-asan/ and
# runs the whole ctest suite in it: unit, GL (headless EGL; Mesa llvmpipe without a GPU),
# end-to-end tests of the sanitized phasecast binary and the viewer tests (under Xvfb). Any
# memory error, leak or undefined behaviour in our code fails the run. The sanitizer options are
# compiled into every executable (cmake/sanitizers/DefaultOptions.cpp, with the reason for each;
# leak suppressions of system libraries in cmake/sanitizers/lsan.supp), so that a test run by
# hand in build-asan/ behaves as here. Time limits given as TIMEOUT properties are scaled for
# this build (cmake/Sanitizers.cmake); the others get 4 x the plain suite's 600 s.
#   JOBS       parallel compile jobs and tests (default: the number of cores)
#   CTEST_ARGS extra ctest arguments, e.g. CTEST_ARGS="-R Reader|Nifti" or "-L gl"
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-asan}
jobs=${JOBS:-$(nproc)}
config=()
if command -v ccache >/dev/null; then
  config+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# clang compiles the sanitized code about three times faster than gcc (it is in
# scripts/packages.txt for the fuzzers anyway); gcc's ASan and UBSan work too, where it is absent.
if command -v clang++ >/dev/null; then
  config+=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)
fi

start=$(date +%s)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHASECAST_SANITIZE=ON -DPHASECAST_BUILD_TESTS=ON \
  "${config[@]}" >"$build.configure.log"
ninja -C "$build" -j"$jobs"
built=$(date +%s)
echo "sanitize.sh: ASan+UBSan build in $((built - start)) s"

# A virtual display for the viewer tests; GL tests use EGL and need none.
status=0
# shellcheck disable=SC2086
xvfb-run -a -s "-screen 0 1600x1200x24" ctest --test-dir "$build" --output-on-failure --timeout 2400 -j"$jobs" \
  ${CTEST_ARGS:-} || status=1
echo "sanitize.sh: sanitized suite in $(($(date +%s) - built)) s"
exit $status
