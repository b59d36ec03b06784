#!/usr/bin/env bash
# Set up, build and run the demo: the viewer on the built-in beating heart, or, with no
# display, the demo rendered headless to PNG files.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
exec ./build/apps/phasecast
