#!/usr/bin/env bash
# Second README command: the whole test suite, the Polyhedron demo plugin and its test under
# Xvfb included.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
bash scripts/build.sh -DCGAL_CONSISTENT_CROSS_FIELDS_BUILD_DEMO_PLUGIN=ON
cd build && ctest -j"$(nproc)" --output-on-failure
