#!/usr/bin/env bash
# Second README command: the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
bash scripts/build.sh
cd build && ctest -j"$(nproc)" --output-on-failure
