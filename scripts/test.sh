#!/usr/bin/env bash
# Quick start, command 2: install what is missing, build (Release), run every test, then the
# scenario regression gate (`owcomm check`: every scenarios/*.yaml with an expect: block, the
# fault scenarios on 8 seeds, those of scripts/fault-scenarios-pending.txt reported only; exit 1
# naming the scenario and metric of any regression), then the function-size gate
# (scripts/check-function-size.sh: exit 1 naming every function over 80 lines), then the robot
# side's unit tests under AddressSanitizer + UndefinedBehaviorSanitizer and the fuzz targets
# (scripts/test-sanitized.sh, scripts/fuzz.sh: clang, build-fuzz/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# each stage's wall time on stderr at its end ("test.sh: STAGE: N s"), for the CI's budget
stage() {
  local name="$1" start=$SECONDS
  shift
  "$@"
  echo "test.sh: $name: $((SECONDS - start)) s" >&2
}
build_dir="${OWCOMM_BUILD_DIR:-$here/build}"
jobs="${OWCOMM_JOBS:-$(nproc)}"
stage install-deps "$here/scripts/install-deps.sh"
stage build "$here/scripts/build.sh"
stage ctest ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
stage check "$build_dir/apps/owcomm/owcomm" check --jobs "$jobs" \
  --pending "$here/scripts/fault-scenarios-pending.txt"
# no function over 80 lines (universal-ctags, which install-deps.sh above installs where missing)
OWCOMM_JOBS="$jobs" stage function-size "$here/scripts/check-function-size.sh" "$build_dir"
# the robot side's unit tests under ASan + UBSan; each fuzz target that is on for
# $OWCOMM_FUZZ_SECONDS (10 s) on its corpus (docs/fuzzing.md)
stage sanitized "$here/scripts/test-sanitized.sh"
stage fuzz "$here/scripts/fuzz.sh"
