#!/usr/bin/env bash
# First README command: install, build the program (only), and run the main job on a
# symmetric real mesh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
bash scripts/build.sh --program-only
mkdir -p out
tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C out --strip-components=2 data/meshes/mushroom.off
build/consistent_cross_fields --mesh out/mushroom.off --symmetry auto \
  --field out/mushroom.field --singularities out/mushroom.sing \
  --quads out/mushroom_quads.obj --stats out/mushroom.json
build/render_mesh --irregular out/mushroom_quads.obj out/mushroom_quads.png
echo "wrote out/mushroom.field, out/mushroom.sing, out/mushroom_quads.obj (and .png), out/mushroom.json"
