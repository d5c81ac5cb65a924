#!/usr/bin/env bash
# Configures and builds SpudLab into build/: optimised (-O2) with line tables (-g1), so
# backtraces, perf and sanitizer reports name functions and lines. Full -g (variables for
# gdb) makes the build half as long again on 2 cores; pass
# -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g -DNDEBUG" when you need it.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "$@" >/dev/null
cmake --build build -j "$(nproc)"
