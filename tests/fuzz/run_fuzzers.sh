#!/usr/bin/env bash
# Builds the libFuzzer targets (the fuzz preset: clang, ASan + UBSan) and
# runs each for FUZZ_SECONDS (default 60) on a fresh copy of its seeds: the
# demos' scenes and tests/bad_inputs' scenes for fuzz_scene, the mesh test
# data and tests/fuzz/seeds for the mesh readers, and every earlier finding
# in tests/fuzz/regressions/TARGET. Two targets run at a time (one per
# core). A crash, a leak, a timeout (10 s on one input) or an allocation
# above 4 GiB fails the script and leaves the input in build/fuzz/findings/
# TARGET (README: add it to tests/fuzz/regressions/ with its fix).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${FUZZ_SECONDS:-60}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"
root=build/fuzz
rm -rf "$root/corpus" "$root/findings"
seed() {  # seed TARGET FILES...: copies the files that exist into its corpus
  local t=$1; shift
  mkdir -p "$root/corpus/$t" "$root/findings/$t"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$root/corpus/$t/"; done
  return 0
}
shopt -s nullglob
seed scene demos/*.yaml demos/*/*.yaml tests/bad_inputs/*.yaml tests/bad_inputs/*/*.yaml \
  tests/fuzz/regressions/scene/*
seed msh tests/engine/mesh/data/*.msh demos/plate/plate.msh tests/bad_inputs/*.msh \
  tests/bad_inputs/*/*.msh tests/fuzz/regressions/msh/*
seed vtk tests/fuzz/seeds/*.vtk tests/bad_inputs/*.vtk tests/bad_inputs/*/*.vtk \
  tests/fuzz/regressions/vtk/*
seed vtu tests/fuzz/seeds/*.vtu tests/bad_inputs/*.vtu tests/bad_inputs/*/*.vtu \
  tests/fuzz/regressions/vtu/*
run() {
  local t=$1
  LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp" \
    "$root/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -malloc_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$root/findings/$t/" \
    "$root/corpus/$t" >"$root/fuzz_$t.log" 2>&1
  local rc=$?
  local runs
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$root/fuzz_$t.log" | grep -o '[0-9]*$' || echo 0)
  echo "fuzz_$t: $seconds s, $runs inputs, exit $rc"
  if [ $rc -ne 0 ]; then
    grep -m1 -E "ERROR|SUMMARY" "$root/fuzz_$t.log" || true
    ls "$root/findings/$t"
  fi
  return $rc
}
status=0
run scene & a=$!; run msh & b=$!
wait $a || status=1; wait $b || status=1
run vtk & a=$!; run vtu & b=$!
wait $a || status=1; wait $b || status=1
exit $status
