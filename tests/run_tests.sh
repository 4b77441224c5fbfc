#!/usr/bin/env bash
# Set-up, build (warnings are errors) and the whole test suite through ctest;
# then the same tests built with AddressSanitizer + UBSan (STYLE.md 11), at
# -O1 and without -Wmaybe-uninitialized and -Wmismatched-new-delete, which
# GCC 12 raises falsely there (through std::variant, and on a test's counting
# operator new/delete); the release build keeps both, as errors.
# Then the threaded tests under ThreadSanitizer (the tsan preset; libtbb's
# own uninstrumented synchronisation suppressed by tests/tsan.supp) and the
# fuzz targets of our own parsers, a fixed set of inputs each
# (tests/fuzz/run_fuzzers.sh).
# IMPACT_SKIP_ASAN=1, IMPACT_SKIP_TSAN=1, IMPACT_SKIP_FUZZ=1 skip those
# passes (a quicker local run).
set -euo pipefail
cd "$(dirname "$0")/.."
./.ci/setup
jobs=$(nproc)
cmake --preset ci >/dev/null
cmake --build --preset ci -j "$jobs"
ctest --preset ci -j "$jobs" "$@"
if [ "${IMPACT_SKIP_ASAN:-0}" != "1" ]; then
  cmake --preset asan -DIMPACT_WERROR=ON >/dev/null
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -j "$jobs" -LE verification "$@"
fi
# The tests that run the engine on several threads (determinism across
# thread counts, checkpoints, the parallel element and contact passes).
tsan_tests=(test_run test_checkpoint test_internal_forces test_surface_candidates test_allocations)
if [ "${IMPACT_SKIP_TSAN:-0}" != "1" ]; then
  cmake --preset tsan -DIMPACT_WERROR=ON >/dev/null
  cmake --build --preset tsan -j "$jobs" --target "${tsan_tests[@]}"
  ctest --preset tsan -j "$jobs" -R "^($(IFS='|'; echo "${tsan_tests[*]}"))\$" "$@"
fi
if [ "${IMPACT_SKIP_FUZZ:-0}" != "1" ]; then
  ./tests/fuzz/run_fuzzers.sh
fi
