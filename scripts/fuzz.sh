#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang, AddressSanitizer and UBSan into build-fuzz/
# (or $BREP_FUZZ_BUILD_DIR) and runs each for SECONDS (default 60) from its seed corpus.
# Exits non-zero on any finding; the input that triggered it is left in build-fuzz/findings/.
# The mutations start from a fixed seed (-seed=1), so that a short run repeats itself; STEP and
# IGES seeds larger than $BREP_FUZZ_MAX_SEED bytes (default 200000) are left out.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
build=${BREP_FUZZ_BUILD_DIR:-$root/build-fuzz}
jobs=${BREP_JOBS:-$(nproc)}
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(btx_reader_fuzz nurbs_fuzz trim_loops_fuzz cli_readers_fuzz boolean_fuzz step_import_fuzz)

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBREP_FUZZ=ON \
  -DBREP_BUILD_TESTS=OFF -DBREP_BUILD_EXAMPLES=OFF -DBREP_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

# Seeds: the bundled models for the text format; small OCCT samples for STEP and IGES, each
# behind the format byte step_import_fuzz reads first.
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$build/findings"
for t in "${targets[@]}"; do mkdir -p "$seeds/$t"; done
mkdir -p "$seeds/btx_reader_fuzz" "$seeds/step_import_fuzz" "$seeds/cli_readers_fuzz"
cp "$root"/examples/data/*.btx "$root"/tests/apps/data/*.btx "$seeds/btx_reader_fuzz/"
# The CLI readers: a points file (first byte even) and a loops file (odd).
printf '\000# points\n0 0 0\n1.5 -2 3e-3\n\n0.25 0.5 0.75\n' > "$seeds/cli_readers_fuzz/points"
printf '\001island polygon 0.1 0.1 0.9 0.1 0.9 0.9 0.1 0.9\nlake circle 0.5 0.5 0.2\nisland spline 0.45 0.45 0.55 0.45 0.5 0.55\n' \
  > "$seeds/cli_readers_fuzz/loops"
samples=/usr/share/opencascade/data
for f in "$samples"/step/*.st*p "$samples"/iges/*.ig*s; do
  [ -f "$f" ] || continue
  [ "$(stat -c %s "$f")" -le "${BREP_FUZZ_MAX_SEED:-200000}" ] || continue
  case "$f" in *.ig*s) byte='\001' ;; *) byte='\000' ;; esac
  { printf "$byte"; cat "$f"; } > "$seeds/step_import_fuzz/$(basename "$f")"
done

status=0
# Inputs that once failed (fuzz/regressions/TARGET/*) run first, once each.
for t in "${targets[@]}"; do
  dir="$root/fuzz/regressions/$t"
  [ -d "$dir" ] || continue
  if ! ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 "$build/fuzz/$t" "$dir"/* >"$build/$t.regressions.log" 2>&1; then
    echo "fuzz: $t fails on a regression input (see $build/$t.regressions.log)" >&2
    tail -40 "$build/$t.regressions.log" >&2
    status=1
  fi
done
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  echo "fuzz: $t for ${seconds}s"
  # OCCT keeps caches for the process's life: leaks are not findings here.
  if ! ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
      "$build/fuzz/$t" -seed=1 -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=200000 \
      -artifact_prefix="$build/findings/$t-" -print_final_stats=1 "$corpus" "$seeds/$t" 2>"$build/$t.log"; then
    echo "fuzz: $t found a failure (see $build/$t.log and $build/findings/)" >&2
    tail -40 "$build/$t.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/$t.log" | sed "s/^/fuzz: $t /"
  fi
done
exit $status
