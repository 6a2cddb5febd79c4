#!/usr/bin/env bash
# First README command: install, build, and run the main job on a symmetric real mesh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
bash scripts/build.sh
mkdir -p out
tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C out --strip-components=2 data/meshes/cow.off
build/consistent_cross_fields --mesh out/cow.off --symmetry z \
  --field out/cow.field --singularities out/cow.sing --stats out/cow.json
echo "wrote out/cow.field, out/cow.sing, out/cow.json"
