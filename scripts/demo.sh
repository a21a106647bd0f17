#!/usr/bin/env bash
# The main job: set up, build, and run the engine on the bundled example data, writing the
# results to out/: a Boolean on the bundled solids (a free-form blob drilled by a cylinder)
# written as STEP and checked, meshed as a watertight STL and ray-traced from its exact surfaces
# as a PNG; then the tour of the NURBS kernel, a hierarchical spline surface edited on three
# levels, a smooth connection of two trimmed faces, and exact primitives.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"
build=${BREP_BUILD_DIR:-$root/build}
mkdir -p "$root/out"
"$build/apps/brep" --version
"$build/examples/geom_tour" "$root/examples/data/vase_profile.txt" "$root/out"
echo
"$build/examples/hss_panel" "$root/out"
echo
"$build/examples/connect_surfaces" "$root/out"
echo
brep="$build/apps/brep"
"$brep" boolean difference "$root/examples/data/blob.btx" "$root/examples/data/drill.btx" -o "$root/out/drilled_blob.step"
"$brep" check "$root/out/drilled_blob.step"
"$brep" mesh "$root/out/drilled_blob.step" -o "$root/out/drilled_blob.stl"
"$brep" render "$root/out/drilled_blob.step" -o "$root/out/drilled_blob.png" --colors-from "$root/examples/data/blob.btx"
echo
"$brep" make sphere --radius 2 --center 0,0,1 -o "$root/out/sphere.btx"
"$brep" make torus --major 3 --minor 0.75 --axis 1,1,0 -o "$root/out/torus.btx"
"$brep" make blob --radius 1.5 --seed 7 -o "$root/out/blob.step"
"$brep" convert "$root/out/torus.btx" "$root/out/torus.step"
"$brep" info "$root/out/torus.step" --json
