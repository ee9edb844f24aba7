#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The checks CI runs after the README's test command (packaging/test.sh):
#   1. the whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/;
#      UBSan halts on the first report),
#   2. the tests that start threads (sweep runner, study threads and figure, training worker,
#      experiments panel, baseline planner, main window, file loads) under ThreadSanitizer (build-tsan/,
#      test targets only),
#   3. a bounded fuzz campaign: packaging/fuzz.sh FUZZ_SECONDS (default 60) per target.
# Every stage must be clean; each prints its wall time. Suppressions (packaging/sanitizers/)
# hold proven third-party reports only.
#   packaging/ci-hardening.sh [asan] [tsan] [fuzz]     (default: all three)
set -euo pipefail
cd "$(dirname "$0")/.."
stages=("$@")
[ ${#stages[@]} -gt 0 ] || stages=(asan tsan fuzz)
jobs=$(nproc 2>/dev/null || echo 2)
supp=$PWD/packaging/sanitizers
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Threaded tests: every test of these suites runs under ThreadSanitizer.
tsan_tests='^(SweepRunner|Study|StudyThreads|SweepFigure|SweepPlan|TrainingWorker|ExperimentsPanel|AppBaselineTest|MainWindowTest|FieldLoading|StartClean)\.'
summary=()

stage() {  # stage NAME COMMAND...: runs, times and records one stage
  local name=$1 start end
  shift
  echo "=== hardening: $name"
  start=$(date +%s)
  "$@"
  end=$(date +%s)
  summary+=("$name: $((end - start)) s")
  echo "=== hardening: $name done in $((end - start)) s"
}

asan() {
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" \
    -DOCEANRL_SANITIZE=ON -DOCEANRL_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
  cmake --build build-asan -j"$jobs"
  (cd build-asan &&
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
    LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0 \
    UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j"$jobs" --timeout 1200)
}

tsan() {
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" \
    -DOCEANRL_TSAN=ON -DOCEANRL_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
  cmake --build build-tsan -j"$jobs" --target oceanrl_core_tests oceanrl_ui_tests
  (cd build-tsan &&
    TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$supp/tsan.supp" \
    QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j"$jobs" --timeout 1200 -R "$tsan_tests")
}

# CI's campaign is bounded by run count with a fixed seed, so it repeats exactly; the time
# bound only guards against a slow machine.
fuzz() {
  FUZZ_SEED=${FUZZ_SEED:-1} FUZZ_RUNS_TEXT=${FUZZ_RUNS_TEXT:-100000} \
    FUZZ_RUNS_NETCDF=${FUZZ_RUNS_NETCDF:-300} bash packaging/fuzz.sh "${FUZZ_SECONDS:-600}"
}

for s in "${stages[@]}"; do
  case $s in
    asan) stage "ASan+UBSan suite" asan ;;
    tsan) stage "TSan threaded tests" tsan ;;
    fuzz) stage "fuzz campaign" fuzz ;;
    *) echo "unknown stage $s (asan, tsan, fuzz)" >&2; exit 2 ;;
  esac
done
echo "=== hardening: all clean"
printf '    %s\n' "${summary[@]}"
