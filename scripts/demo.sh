#!/usr/bin/env bash
# The main job: set up, build, and run the engine on the bundled example data, writing the
# results to out/. Until Booleans land, the job is the tour of the NURBS kernel (geom/).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"
build=${BREP_BUILD_DIR:-$root/build}
mkdir -p "$root/out"
"$build/apps/brep" --version
"$build/examples/geom_tour" "$root/examples/data/vase_profile.txt" "$root/out"
