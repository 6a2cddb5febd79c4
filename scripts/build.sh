#!/usr/bin/env bash
# Configure and build in Release (tests, examples and benchmarks included). Extra arguments
# go to the CMake configuration (e.g. -DCGAL_CONSISTENT_CROSS_FIELDS_BUILD_DEMO_PLUGIN=ON).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS=ON \
  -DCGAL_CONSISTENT_CROSS_FIELDS_BUILD_EXAMPLES=ON -DCGAL_CONSISTENT_CROSS_FIELDS_BUILD_BENCHMARKS=ON "$@" > build.log
cmake --build build -j"$(nproc)" >> build.log
