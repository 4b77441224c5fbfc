#!/usr/bin/env bash
# Set-up, build (warnings are errors) and the whole test suite through ctest;
# then the same tests built with AddressSanitizer + UBSan (STYLE.md 11), at
# -O1 and without -Wmaybe-uninitialized and -Wmismatched-new-delete, which
# GCC 12 raises falsely there (through std::variant, and on a test's counting
# operator new/delete); the release build keeps both, as errors. UBSan's
# pointer checks (null, alignment, object-size, pointer-overflow, vptr) are
# left out: they instrument every access, which more than doubled the
# pass's compile time (impact_contact's unit: 72 s with them, 33 s without,
# measured 2026-12-21), and ASan already stops a bad access; the checks of
# arithmetic (signed overflow, shifts, division, float casts, bounds,
# bool/enum values, a missing return) stay.
# Then the threaded cases under ThreadSanitizer (the tsan preset; libtbb's
# and VTK's uninstrumented synchronisation suppressed by tests/tsan.supp),
# and the fuzz targets of our own parsers and the VTK readers, a fixed set
# of inputs each (tests/fuzz/run_fuzzers.sh). The CI-like presets (ci,
# asan, tsan, fuzz) build the libraries as unity builds (IMPACT_UNITY,
# CMakeLists.txt), which a build from scratch needs less time for.
# The `long` tests (the full-size 3D Taylor bar, about 2 minutes; its
# CI-sized mesh runs in test_taylor_bar) run with IMPACT_LONG=1.
# IMPACT_SKIP_ASAN=1, IMPACT_SKIP_TSAN=1, IMPACT_SKIP_FUZZ=1 skip those
# passes (a quicker local run).
set -euo pipefail
cd "$(dirname "$0")/.."
./.ci/setup
jobs=$(nproc)
cmake --preset ci >/dev/null
cmake --build --preset ci -j "$jobs"
long=(-LE long)
[ "${IMPACT_LONG:-0}" = "1" ] && long=()
ctest --preset ci -j "$jobs" "${long[@]}" "$@"
if [ "${IMPACT_SKIP_ASAN:-0}" != "1" ]; then
  cmake --preset asan -DIMPACT_WERROR=ON >/dev/null
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -j "$jobs" -LE verification "$@"
fi
# Under ThreadSanitizer, the cases that run the engine on several threads
# (TSan makes them 10-30 times slower, so the quick ones): determinism
# across thread counts, a resumed run with body contact, the parallel
# element pass and the contact candidates. EXECUTABLE:GTEST_FILTER.
tsan_cases=("test_run:Run.HistoryIsBitwiseIdenticalForOneAndTwoThreads"
            "test_checkpoint:Checkpoint.TwoBodiesMortarAndPlasticity"
            "test_internal_forces:*" "test_surface_candidates:*")
if [ "${IMPACT_SKIP_TSAN:-0}" != "1" ]; then
  cmake --preset tsan -DIMPACT_WERROR=ON >/dev/null
  cmake --build --preset tsan -j "$jobs" --target test_run test_checkpoint test_internal_forces \
    test_surface_candidates
  supp="$PWD/tests/tsan.supp"
  for c in "${tsan_cases[@]}"; do
    echo "tsan: ${c%%:*} --gtest_filter=${c#*:}"
    (cd build/tsan/tests/engine &&
      TSAN_OPTIONS="suppressions=$supp halt_on_error=1 report_signal_unsafe=0" \
        "./${c%%:*}" --gtest_filter="${c#*:}" --gtest_brief=1)
  done
fi
if [ "${IMPACT_SKIP_FUZZ:-0}" != "1" ]; then
  ./tests/fuzz/run_fuzzers.sh
fi
