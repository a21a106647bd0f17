#!/usr/bin/env bash
# Set up, build, and run the whole test suite; exits non-zero when any test fails.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" -DBREP_WERROR=ON
build=${BREP_BUILD_DIR:-$root/build}
ctest --test-dir "$build" --output-on-failure -j "${BREP_JOBS:-$(nproc)}"
