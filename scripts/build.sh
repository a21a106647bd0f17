#!/usr/bin/env bash
# Configures and builds the engine in Release into build/ (or $BREP_BUILD_DIR); extra
# arguments go to CMake (for example -DBREP_BUILD_BENCH=ON).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BREP_BUILD_DIR:-$root/build}
jobs=${BREP_JOBS:-$(nproc)}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j "$jobs"
