#!/usr/bin/env bash
# The main job: installs the packages, builds, integrates the sample set of polygons with every
# method and precision (a table of order, value, error against the ground truth and time), then
# renders the default scene (assets/scenes/room_spheres.gltf, 320x180) with every method - the
# exact CPU reference (GGX, and Phong for arvo), sh at orders 2, 5 and 8, sh-legendre, ltc, arvo -
# and writes the comparison: out/comparison.png (each method and its error heat map, labelled
# with its frame time and RMSE) and out/comparison.md (the table of time per frame and error).
# Arguments go to the sample table (e.g. --orders 2,5,10).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)" --target shclip-sample-table shclip-render-reference shclip-render
build/tools/sample_table/shclip-sample-table "$@"
echo
echo "Rendering the default scene with every method (320x180) and writing the comparison to out/:"
scripts/python-with-matplotlib.sh tools/compare_methods/compare_methods.py --build build --out out \
  --scene assets/scenes/room_spheres.gltf --size 320x180 --orders 2,5,8
