#!/usr/bin/env bash
# Builds SpudLab and runs the whole test suite under CTest (offscreen Qt platform).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
export QT_QPA_PLATFORM=offscreen
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
