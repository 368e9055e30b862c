#!/usr/bin/env bash
# The libFuzzer targets of fuzz/ (docs/fuzzing.md): builds them (clang, OWCOMM_FUZZ=ON: ASan +
# UBSan + libFuzzer, into build-fuzz/ through ccache) and runs each target of the list below that
# is on for a bounded time on a copy of its seed corpus fuzz/corpus/<target>/seed-* (what it
# finds new is not written into the source tree), then the generated deep inputs through the
# loaders. Exit 1 naming the target and the saved reproducer when a run fails.
#
#   scripts/fuzz.sh                  the CI run: every target that is on, $OWCOMM_FUZZ_SECONDS
#                                    (default 10) each
#   scripts/fuzz.sh --all            every target, also those that are off
#   scripts/fuzz.sh --findings       runs each known reproducer (fuzz/corpus/*/finding-MODE-*) once and
#                                    says whether it still fails (exit 0 either way)
#   scripts/fuzz.sh --long [TARGET]  TARGET (default robot_tick) for $OWCOMM_FUZZ_RUNS executions
#                                    (default 1e7), its mode as listed, prints exec/s
#   scripts/fuzz.sh --long-fast [TARGET]  the same without ASan (UBSan and libFuzzer only,
#                                    OWCOMM_FUZZ_ASAN=OFF, at -O2, in build-fuzz-ubsan/): com_tick
#                                    1.5x
#   scripts/fuzz.sh --build-only
#   scripts/fuzz.sh --configure      only configures build-fuzz/ (scripts/test-sanitized.sh)
# $OWCOMM_FUZZ_BUILD_DIR (default build-fuzz), $OWCOMM_JOBS (default nproc), $OWCOMM_FUZZ_NO_BUILD
# (set: use the targets as built); reproducers and the
# log of a failing run go to $OWCOMM_FUZZ_OUT (default build-fuzz/fuzz-out).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
asan=ON
[ "${1:-}" = --long-fast ] && asan=OFF
build_dir="${OWCOMM_FUZZ_BUILD_DIR:-$here/build-fuzz$([ "$asan" = ON ] || echo -ubsan)}"
jobs="${OWCOMM_JOBS:-$(nproc)}"
seconds="${OWCOMM_FUZZ_SECONDS:-10}"
out_dir="${OWCOMM_FUZZ_OUT:-$build_dir/fuzz-out}"
me="fuzz.sh"

# target | mode | CI | max_len. The tick targets' mode (OWCOMM_FUZZ_MODE, fuzz/fuzz_support.hpp):
# "full" any value; "plausible" finite readings within the sensors' full scale; "nonfinite" only
# NaN and Inf in the readings. The loaders': "load" the loader's contract only (a result or its
# documented exception), "full" also the loaded model. CI runs the "full" modes (they feed
# everything the others do); the narrower modes and scenario_loader are off in CI, run by --all:
# scenario_loader links the scenarios library, so the sanitized build would compile the
# simulator and MuJoCo's glue too (docs/fuzzing.md, CI cost). A defect found is fixed and its
# input kept as a seed-* of the target's corpus; while it is not fixed, its reproducer is kept as
# fuzz/corpus/<target>/finding-MODE-* and the target is off (`--findings` replays them).
targets=(
  "scenario_loader full off 4096"
  "urdf_loader load off 8192"
  "urdf_loader full on 8192"
  "com_tick nonfinite off 641"
  "robot_tick nonfinite off 641"
  "com_tick plausible off 641"
  "robot_tick plausible off 641"
  "com_tick full on 641"
  "robot_tick full off 641"
)
# generated inputs (fuzz/make_seeds.py --deep): target | file | CI
deep_inputs=(
  "urdf_loader deep.urdf off"
  "scenario_loader deep.yaml off"
)

# configure: the one sanitized build (scripts/test-sanitized.sh uses it too). -O1 with line
# tables only and Eigen's assertions on (no NDEBUG): ASan's recommended level, and half the
# compile time of -O2 -g (docs/fuzzing.md, CI cost). The UBSan-only build of --long-fast, which
# only the long runs use, at -O2: robot_tick 1.3x the executions per second of -O1
# (docs/fuzzing.md, robot_tick's long run)
opt=-O1
[ "$asan" = ON ] || opt=-O2
configure() {
  cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug \
    "-DCMAKE_CXX_FLAGS_DEBUG=$opt -gline-tables-only" -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DOWCOMM_FUZZ=ON -DOWCOMM_FUZZ_ASAN="$asan" \
    -DOWCOMM_BUILD_BENCH=OFF -DOWCOMM_WITH_PYTHON=OFF >/dev/null
}

build() {
  [ -n "${OWCOMM_FUZZ_NO_BUILD:-}" ] && return 0
  configure
  # the CI run builds only the targets that are on (scenario_loader would compile the simulator)
  local names=() name on
  for entry in "${targets[@]}"; do
    read -r name _ on _ <<<"$entry"
    [ "$on" = on ] || [ "$all" = 1 ] && names+=("fuzz-$name")
  done
  cmake --build "$build_dir" -j "$jobs" --target $(printf '%s\n' "${names[@]}" | sort -u)
}

# fuzz_run TARGET MODE MAX_LEN LIBFUZZER_OPTIONS...: the target on a fresh copy of its seeds
fuzz_run() {
  local name="$1" mode="$2" max_len="$3"
  shift 3
  local work
  work="$(mktemp -d)"
  cp "$here/fuzz/corpus/$name"/seed-* "$work/"
  mkdir -p "$out_dir"
  local log="$out_dir/$name-$mode.log" status=0
  local start=$SECONDS
  OWCOMM_FUZZ_MODE="$mode" "$build_dir/fuzz/fuzz-$name" -max_len="$max_len" -timeout=20 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$out_dir/$name-$mode-" "$@" \
    "$work" >"$log" 2>&1 || status=$?
  rm -rf "$work"
  local runs rate
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  echo "$me: $name ($mode): ${runs:-?} executions, ${rate:-?} exec/s, $((SECONDS - start)) s"
  if [ "$status" -ne 0 ]; then
    echo "$me: $name ($mode) FAILED (exit $status); log $log, reproducer:" >&2
    ls "$out_dir/$name-$mode-"* 2>/dev/null | grep -v '\.log$' >&2 || true
    grep -m3 -E 'fuzz check failed|ERROR: (Address|Undefined|libFuzzer)|runtime error' "$log" >&2 || true
    return 1
  fi
}

# deep_run: the generated deep inputs, once each
deep_run() {
  local gen failed=0
  gen="$(mktemp -d)"
  python3 "$here/fuzz/make_seeds.py" --deep "$gen"
  for entry in "${deep_inputs[@]}"; do
    read -r name file on <<<"$entry"
    [ "$on" = on ] || [ "$all" = 1 ] || continue
    if OWCOMM_FUZZ_MODE=load "$build_dir/fuzz/fuzz-$name" "$gen/$file" >"$out_dir/$name-$file.log" 2>&1; then
      echo "$me: $name on generated $file: ok"
    else
      echo "$me: $name on generated $file FAILED; log $out_dir/$name-$file.log" >&2
      grep -m2 -E 'ERROR: |fuzz check failed' "$out_dir/$name-$file.log" >&2 || true
      failed=1
    fi
  done
  rm -rf "$gen"
  return "$failed"
}

findings() {
  local f name mode
  for f in "$here"/fuzz/corpus/*/finding-*; do
    [ -e "$f" ] || continue
    name="$(basename "$(dirname "$f")")"
    # finding-MODE-…: replayed in that mode
    mode="$(basename "$f" | cut -d- -f2)"
    if OWCOMM_FUZZ_MODE="$mode" "$build_dir/fuzz/fuzz-$name" "$f" >/dev/null 2>&1; then
      echo "$me: $name: $(basename "$f"): passes now (fixed?)"
    else
      echo "$me: $name: $(basename "$f"): still fails"
    fi
  done
}

# ccache: paths relative to the tree, so that another clone hits the same cache
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
all=0
case "${1:-}" in
  --configure) configure; exit 0 ;;
  --build-only) all=1; build; exit 0 ;;
  --findings) all=1; build; findings; exit 0 ;;
  --long | --long-fast)
    build
    long="${2:-robot_tick}"
    for entry in "${targets[@]}"; do
      read -r name mode on max_len <<<"$entry"
      if [ "$name" = "$long" ] && [ "$on" = on ]; then
        fuzz_run "$name" "$mode" "$max_len" -runs="${OWCOMM_FUZZ_RUNS:-10000000}"
        exit $?
      fi
    done
    echo "$me: no target '$long' that is on" >&2
    exit 2
    ;;
  --all) all=1 ;;
  "") ;;
  *) echo "usage: $me [--all | --findings | --long [TARGET] | --long-fast [TARGET] | --build-only | --configure]" >&2; exit 2 ;;
esac

build
mkdir -p "$out_dir"
failed=0
for entry in "${targets[@]}"; do
  read -r name mode on max_len <<<"$entry"
  if [ "$on" != on ] && [ "$all" != 1 ]; then
    echo "$me: $name ($mode): off in CI (scripts/fuzz.sh --all)"
    continue
  fi
  fuzz_run "$name" "$mode" "$max_len" -max_total_time="$seconds" || failed=1
done
deep_run || failed=1
exit "$failed"
