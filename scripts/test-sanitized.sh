#!/usr/bin/env bash
# The robot side's unit tests under AddressSanitizer + UndefinedBehaviorSanitizer
# (-fno-sanitize-recover=all: the first report fails the run), built in the fuzz build
# (scripts/fuzz.sh --configure: clang, OWCOMM_FUZZ=ON, build-fuzz/, ccache): the estimator, the
# robot-side pipeline and the URDF kinematics. The harness-driven tests (scenarios, sim/,
# renders/) and the allocation-counting executables (their malloc interposer does not start
# under ASan) are left to the Release ctest (docs/fuzzing.md, CI cost).
#
#   scripts/test-sanitized.sh        builds and runs them; exit 1 naming the failing executable
# $OWCOMM_FUZZ_BUILD_DIR (default build-fuzz), $OWCOMM_JOBS (default nproc).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${OWCOMM_FUZZ_BUILD_DIR:-$here/build-fuzz}"
jobs="${OWCOMM_JOBS:-$(nproc)}"
me="test-sanitized.sh"

# executable (under build_dir/tests) | gtest filter
# The robot side's estimator and pipeline, within the CI budget. Left to the Release ctest: the
# Monte-Carlo consistency, accuracy and recovery tests (seeds × thousands of ticks of code the
# other tests run too: 3 of the 4 minutes of the estimator's under ASan with the tests at -O0);
# the URDF kinematics, whose loaders the urdf_loader fuzz target runs under ASan + UBSan (its
# tests and the MuJoCo cross-checks' build would add a minute); the allocation counters (their
# malloc interposer does not start under ASan); the scenarios (the simulator built sanitized).
suites=(
  "estimator/owcomm-test-estimator -Consistency.*:ComEstimatorAccuracy.*:ComEstimatorRecovery.*"
  "robot/owcomm-test-robot *"
)

export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
OWCOMM_FUZZ_BUILD_DIR="$build_dir" "$here/scripts/fuzz.sh" --configure
names=()
for entry in "${suites[@]}"; do
  read -r exe _ <<<"$entry"
  names+=("$(basename "$exe")")
done
cmake --build "$build_dir" -j "$jobs" --target "${names[@]}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=0
for entry in "${suites[@]}"; do
  read -r exe filter <<<"$entry"
  start=$SECONDS
  log="$(mktemp)"
  if "$build_dir/tests/$exe" --gtest_filter="$filter" --gtest_brief=1 >"$log" 2>&1; then
    echo "$me: $(basename "$exe"): $(grep -m1 -o '[0-9]* tests\? from .* ran' "$log" || echo ok)" \
      "($((SECONDS - start)) s)"
  else
    echo "$me: $(basename "$exe") FAILED ($((SECONDS - start)) s):" >&2
    grep -E 'FAILED|ERROR: |runtime error' "$log" | head -20 >&2 || tail -20 "$log" >&2
    failed=1
  fi
  rm -f "$log"
done
exit "$failed"
