#!/usr/bin/env bash
# Builds the libFuzzer targets (the fuzz preset: clang, ASan + UBSan) and
# runs each on a fresh copy of its seeds. By default (CI) a fixed number of
# inputs from a fixed random seed, so that a commit passes or fails the same
# way on every run, about a minute per target here: FUZZ_RUNS (6000) for
# the scene loader and the Gmsh reader, FUZZ_VTK_RUNS (1500) for the VTK
# readers, which fork a child per input (about 30 inputs a second under
# ASan). FUZZ_SECONDS=N instead runs each for N seconds from a random seed
# (a search for new findings, by hand). The seeds: the
# demos' scenes and tests/bad_inputs' scenes for fuzz_scene, the mesh test
# data and tests/fuzz/seeds for the mesh readers, and every earlier finding
# in tests/fuzz/regressions/TARGET. Two targets run at a time (one per
# core). A crash, a leak, a timeout (10 s on one input) or an allocation
# above 4 GiB fails the script and leaves the input in build/fuzz/findings/
# TARGET (README: add it to tests/fuzz/regressions/ with its fix).
set -euo pipefail
cd "$(dirname "$0")/../.."
budget() {  # budget TARGET: libFuzzer's flags for how long it runs
  if [ -n "${FUZZ_SECONDS:-}" ]; then
    echo "-max_total_time=$FUZZ_SECONDS"
  elif [ "$1" = vtk ] || [ "$1" = vtu ]; then
    echo "-runs=${FUZZ_VTK_RUNS:-1500} -seed=1"
  else
    echo "-runs=${FUZZ_RUNS:-6000} -seed=1"
  fi
}
# FUZZ_TARGETS: which to run (all four by default).
read -r -a targets <<<"${FUZZ_TARGETS:-scene msh vtk vtu}"
cmake --preset fuzz >/dev/null
cmake --build build/fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null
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
  local rc=0 flags
  read -r -a flags <<<"$(budget "$t")"
  LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp" \
    "$root/tests/fuzz/fuzz_$t" "${flags[@]}" -timeout=10 -rss_limit_mb=4096 \
    -malloc_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$root/findings/$t/" \
    "$root/corpus/$t" >"$root/fuzz_$t.log" 2>&1 || rc=$?
  local runs
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$root/fuzz_$t.log" | tail -n 1 |
    grep -o '[0-9]*$' || echo 0)
  echo "fuzz_$t: ${flags[*]}: $runs inputs run, exit $rc"
  if [ $rc -ne 0 ]; then
    grep -m1 -E "ERROR|SUMMARY" "$root/fuzz_$t.log" || true
    ls "$root/findings/$t"
  fi
  return $rc
}
status=0
for ((k = 0; k < ${#targets[@]}; k += 2)); do
  run "${targets[k]}" & a=$!
  b=""
  if ((k + 1 < ${#targets[@]})); then run "${targets[k + 1]}" & b=$!; fi
  wait $a || status=1
  [ -z "$b" ] || wait $b || status=1
done
exit $status
