#!/usr/bin/env bash
# Configure and build in Release (tests, examples and benchmarks included). Extra arguments
# go to the CMake configuration (e.g. -DCGAL_CONSISTENT_CROSS_FIELDS_BUILD_DEMO_PLUGIN=ON).
# With --program-only as the first argument, only the program and render_mesh are built
# (the first README command: a few minutes instead of the whole tree).
set -euo pipefail
cd "$(dirname "$0")/.."
targets=()
if [ "${1:-}" = "--program-only" ]; then
  shift
  targets=(--target consistent_cross_fields render_mesh)
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS=ON \
  -DCGAL_CONSISTENT_CROSS_FIELDS_BUILD_EXAMPLES=ON -DCGAL_CONSISTENT_CROSS_FIELDS_BUILD_BENCHMARKS=ON "$@" > build.log
cmake --build build -j"$(nproc)" "${targets[@]}" >> build.log
