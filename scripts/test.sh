#!/usr/bin/env bash
# Set up, build and run the whole test suite: unit, GL (headless EGL; Mesa llvmpipe without a
# GPU), end-to-end and viewer tests (under Xvfb), then the bounded fuzz runs, then the whole
# suite again in an AddressSanitizer + UBSan build (scripts/sanitize.sh, build-asan/). Tests
# that need ../shared/data skip with a message without it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
status=0
# A virtual display for the viewer tests; GL tests use EGL and need none.
xvfb-run -a -s "-screen 0 1600x1200x24" ctest --test-dir build --output-on-failure --timeout 600 -j2 || status=1
if [ -f scripts/fuzz.sh ]; then bash scripts/fuzz.sh || status=1; fi
if [ -f scripts/sanitize.sh ]; then bash scripts/sanitize.sh || status=1; fi
exit $status
