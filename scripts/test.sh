#!/usr/bin/env bash
# Set up, build, and run the whole test suite; exits non-zero when any test fails.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" -DBREP_WERROR=ON
build=${BREP_BUILD_DIR:-$root/build}
ctest --test-dir "$build" --output-on-failure -j "${BREP_JOBS:-$(nproc)}"
# Every fuzz target for a short fixed time (docs/ROBUSTNESS.md); BREP_FUZZ_SECONDS=0 skips it.
if [ "${BREP_FUZZ_SECONDS:-15}" != 0 ]; then
  BREP_FUZZ_MAX_SEED=${BREP_FUZZ_MAX_SEED:-30000} bash "$root/scripts/fuzz.sh" "${BREP_FUZZ_SECONDS:-15}"
fi
