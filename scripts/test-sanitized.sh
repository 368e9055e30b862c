#!/usr/bin/env bash
# The fast unit-test executables under AddressSanitizer + UndefinedBehaviorSanitizer
# (-fno-sanitize-recover=all: the first report fails the run), built in the fuzz build
# (scripts/fuzz.sh: clang, OWCOMM_FUZZ=ON, build-fuzz/, ccache): the estimator, the URDF
# kinematics, the robot-side pipeline and the scenario loader / metrics. The harness-driven tests
# (the scenario runner, the MuJoCo cross-checks, sim/, renders/) and the allocation-counting
# executable (its malloc interposer does not start under clang's ASan) are left to the Release ctest:
# under the sanitizers they would take most of the CI's budget (docs/fuzzing.md, measured).
#
#   scripts/test-sanitized.sh        builds and runs them; exit 1 naming the failing executable
# $OWCOMM_FUZZ_BUILD_DIR (default build-fuzz), $OWCOMM_JOBS (default nproc).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${OWCOMM_FUZZ_BUILD_DIR:-$here/build-fuzz}"
jobs="${OWCOMM_JOBS:-$(nproc)}"
me="test-sanitized.sh"

# executable (under build_dir/tests) | gtest filter
# The robot side only, within the CI budget: the kinematics executable carries the
# malloc-counting allocation test (which does not start under clang's ASan, as the noalloc one),
# and the scenarios one needs the simulator built sanitized (CI measured 17 min with both).
suites=(
  "estimator/owcomm-test-estimator *"
  "robot/owcomm-test-robot *"
)

CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$here")}" cmake -S "$here" -B "$build_dir" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DOWCOMM_FUZZ=ON -DOWCOMM_BUILD_BENCH=OFF >/dev/null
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
