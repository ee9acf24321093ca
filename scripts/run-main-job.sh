#!/usr/bin/env bash
# The main job: installs the packages, builds, integrates the sample set of polygons with every
# method and precision (a table of order, value, error against the ground truth and time), then
# renders the default scene (assets/scenes/room_spheres.gltf) with the methods that exist so far:
# today the exact CPU `reference` (out/room_spheres_reference.exr and .png, 320x180). The GPU
# methods (sh, sh-legendre, ltc, arvo, mc) and the side-by-side comparison are the open host issue.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)" --target shclip-sample-table shclip-render-reference
build/tools/sample_table/shclip-sample-table "$@"
mkdir -p out
echo
echo "Rendering the default scene with the reference method (320x180):"
build/host/reference/shclip-render-reference assets/scenes/room_spheres.gltf --size 320x180 \
  --out out/room_spheres_reference.exr --png out/room_spheres_reference.png
