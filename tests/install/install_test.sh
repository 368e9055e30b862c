#!/usr/bin/env bash
# Install tests (tests/install/CMakeLists.txt, ctest label "install"). One mode per ctest test:
#   prefix     cmake --install the build into a fresh temporary prefix (outside the source and
#              build folders; its path is kept in $OWCOMM_STATE for the other modes)
#   cmake      configure, build and run consumer/ against the prefix alone (find_package):
#              my_controller (estimator, kinematics), my_harness (scenarios, renders)
#   pkgconfig  compile and link consumer/main.cpp with `pkg-config --cflags --libs owcomm`, run it
#   relocated  copy the prefix elsewhere, hide the source and build folders (a private mount
#              namespace with tmpfs over them) and run the copy's owcomm list / run
#   cleanup    remove the temporary folder
# Environment (set by CMake): OWCOMM_SRC, OWCOMM_BUILD, OWCOMM_STATE, OWCOMM_CMAKE, OWCOMM_CXX,
# OWCOMM_LIBDIR, OWCOMM_BINDIR, OWCOMM_DATADIR, OWCOMM_VERSION, OWCOMM_CONSUMER,
# OWCOMM_EXPECTED_FILES (':'-separated, relative to the prefix), OWCOMM_WITH_HARNESS (1: the
# package has ow::scenarios and ow::renders),
# OWCOMM_STRICT_STRINGS (1: the binaries must not contain the folders' paths, see check_strings),
# OWCOMM_SANITIZE_FLAGS (the sanitizer flags the libraries were built with, for the consumers),
# OWCOMM_PYTHON, OWCOMM_PYTHONDIR (the interpreter and the package's folder below the prefix;
# empty without the Python package).
set -euo pipefail

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# the temporary folder made by `prefix`
root_dir() {
  [[ -f "$OWCOMM_STATE" ]] || fail "no install prefix: the install.prefix test did not run"
  local root
  root="$(cat "$OWCOMM_STATE")"
  [[ -d "$root/prefix" ]] || fail "install prefix $root/prefix is missing"
  echo "$root"
}

# fails if any file below $1 (text or binary) contains the source or the build folder's path;
# where the libraries carry sanitizer source locations or assert() file names
# (OWCOMM_STRICT_STRINGS=0), which a consumer's binary then contains too, only text files count
check_no_tree_paths() {
  local hits binaries="-a"
  if [[ "$OWCOMM_STRICT_STRINGS" != 1 ]]; then
    binaries="-I"
    echo "binaries below $1 not checked for tree paths (debug info, assert() or sanitizer file names in this build)"
  fi
  hits="$(grep -rl "$binaries" -F -e "$OWCOMM_SRC" -e "$OWCOMM_BUILD" "$1" || true)"
  [[ -z "$hits" ]] || fail "these files under $1 name the source or build folder:"$'\n'"$hits"
}

# The consumer's output: mass 74.2 kg, the CoM of the standing humanoid (zero joints) and a DCM
# that, the robot being still, equals the CoM within 1 mm; the robot pipeline's kinematic CoM the
# same CoM in its own world frame (origin 2 cm ahead of the ankles: x − 0.02) to 1e-6 m, and its
# DCM that CoM within 1 mm.
check_consumer_output() {
  local out="$1"
  cat "$out"
  awk '
    function finite(x) { return x ~ /^-?[0-9]+(\.[0-9]+)?$/ }  # printf prints nan, inf
    function near(a, b, tol) { return (a - b) <= tol && (b - a) <= tol }
    $1 == "mass" { mass = $2; n++ }
    $1 == "com" { cx = $2; cy = $3; cz = $4; n++ }
    $1 == "dcm" { dx = $2; dy = $3; dz = $4; n++ }
    $1 == "robot_com" { rx = $2; ry = $3; rz = $4; n++ }
    $1 == "robot_dcm" { px = $2; py = $3; pz = $4; n++ }
    END {
      if (n != 5) { print "FAIL: expected mass, com, dcm, robot_com and robot_dcm lines"; exit 1 }
      if (!finite(px) || !finite(py) || !finite(pz)) { print "FAIL: robot DCM not finite"; exit 1 }
      if (!finite(dx) || !finite(dy) || !finite(dz)) { print "FAIL: DCM not finite"; exit 1 }
      if (!near(mass, 74.2, 0.01)) { print "FAIL: mass " mass ", expected 74.2 kg"; exit 1 }
      # measured with the build-tree kinematics: (0.000863, 0, 0.888679) m
      if (!near(cx, 0.0009, 0.002) || !near(cy, 0, 0.001) || !near(cz, 0.8887, 0.002)) {
        print "FAIL: CoM " cx " " cy " " cz ", expected (0.0009, 0, 0.8887) m"; exit 1
      }
      if (!near(dx, cx, 0.001) || !near(dy, cy, 0.001) || !near(dz, cz, 0.001)) {
        print "FAIL: DCM " dx " " dy " " dz " is not the still CoM " cx " " cy " " cz; exit 1
      }
      if (!near(rx, cx - 0.02, 1e-6) || !near(ry, cy, 1e-6) || !near(rz, cz, 1e-6)) {
        print "FAIL: robot-side CoM " rx " " ry " " rz " is not the CoM less 0.02 m in x"; exit 1
      }
      if (!near(px, rx, 0.001) || !near(py, ry, 0.001) || !near(pz, rz, 0.001)) {
        print "FAIL: robot-side DCM " px " " py " " pz " is not its still CoM"; exit 1
      }
      print "consumer output ok: DCM finite and at the standing CoM, robot side too"
    }' "$out" || fail "consumer output"
}

mode_prefix() {
  if [[ -f "$OWCOMM_STATE" ]]; then
    local old
    old="$(cat "$OWCOMM_STATE")"
    [[ "$old" == */owcomm-install.* ]] && rm -rf "$old"
    rm -f "$OWCOMM_STATE"
  fi
  local tmp="${TMPDIR:-/tmp}" root prefix expected
  case "$tmp/" in
    "$OWCOMM_SRC"/* | "$OWCOMM_BUILD"/*) fail "TMPDIR $tmp is inside the source or build folder" ;;
  esac
  root="$(mktemp -d "$tmp/owcomm-install.XXXXXX")"
  echo "$root" >"$OWCOMM_STATE"
  prefix="$root/prefix"
  "$OWCOMM_CMAKE" --install "$OWCOMM_BUILD" --prefix "$prefix" >"$root/install.log" ||
    { cat "$root/install.log"; fail "cmake --install"; }
  echo "installed $(grep -c '^-- Installing' "$root/install.log") files into $prefix"
  local f
  IFS=: read -ra expected <<<"$OWCOMM_EXPECTED_FILES"
  for f in "${expected[@]}"; do
    [[ -f "$prefix/$f" ]] || fail "not installed: $f"
  done
  echo "the ${#expected[@]} files this build must install are there"
  grep -q "ow::warnings" "$prefix/$OWCOMM_LIBDIR/cmake/owcomm/owcommTargets.cmake" &&
    fail "ow::warnings is part of the installed interface"
  # CMake files, pkg-config file, headers, data: no path into the trees (binaries: relocated)
  check_no_tree_paths "$prefix/include"
  check_no_tree_paths "$prefix/$OWCOMM_LIBDIR/cmake"
  check_no_tree_paths "$prefix/$OWCOMM_LIBDIR/pkgconfig"
  check_no_tree_paths "$prefix/$OWCOMM_DATADIR"
  echo "prefix ok"
}

mode_cmake() {
  local root prefix src bld
  root="$(root_dir)"
  prefix="$root/prefix"
  src="$root/consumer-src"
  bld="$root/consumer-build"
  rm -rf "$src" "$bld"
  cp -r "$OWCOMM_CONSUMER" "$src"  # no file of the consumer stays in the source tree
  # only the prefix: no registry, no inherited search path
  (cd "$root" && env -u CMAKE_PREFIX_PATH -u owcomm_DIR -u owcomm_ROOT "$OWCOMM_CMAKE" \
    -S "$src" -B "$bld" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$OWCOMM_CXX" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF \
    -DCMAKE_CXX_FLAGS="$OWCOMM_SANITIZE_FLAGS" -DCMAKE_EXE_LINKER_FLAGS="$OWCOMM_SANITIZE_FLAGS") \
    >"$root/consumer-configure.log" 2>&1 ||
    { cat "$root/consumer-configure.log"; fail "configure"; }
  grep -qF -- "-- owcomm_DIR: $prefix/" "$root/consumer-configure.log" ||
    { cat "$root/consumer-configure.log"; fail "find_package(owcomm) did not find $prefix"; }
  "$OWCOMM_CMAKE" --build "$bld" -j 1 >"$root/consumer-build.log" 2>&1 ||
    { cat "$root/consumer-build.log"; fail "consumer build"; }
  # compile and link commands, cache, binary: nothing but the prefix and system folders
  check_no_tree_paths "$bld"
  echo "consumer compile command: $(grep -o '"command": "[^"]*' "$bld/compile_commands.json")"
  "$bld/my_controller" "$prefix/$OWCOMM_DATADIR/owcomm/models/owcomm_humanoid.urdf" \
    >"$root/consumer.out" || fail "my_controller exited with $?"
  check_consumer_output "$root/consumer.out"
  [[ "$OWCOMM_WITH_HARNESS" == 1 ]] || return 0
  [[ -x "$bld/my_harness" ]] || fail "my_harness was not built (no ow::scenarios, ow::renders?)"
  (cd "$root" && "$bld/my_harness" "$prefix/$OWCOMM_DATADIR/owcomm" "$root/harness-run") \
    >"$root/harness.out" || fail "my_harness exited with $?"
  cat "$root/harness.out"
  [[ -f "$root/harness-run/summary.json" ]] || fail "my_harness wrote no summary.json"
  awk '$1 == "dcm_est_rmse_m" && $2 ~ /^[0-9]+\.[0-9]+$/ && $2 < 0.008 { ok = 1 }
       END { exit !ok }' "$root/harness.out" || fail "my_harness: no finite dcm_est_rmse_m < 8 mm"
  echo "harness consumer ok: ow::scenarios and ow::renders link and run"
}

mode_pkgconfig() {
  local root prefix flags exe
  root="$(root_dir)"
  prefix="$root/prefix"
  export PKG_CONFIG_PATH="$prefix/$OWCOMM_LIBDIR/pkgconfig"
  [[ "$(pkg-config --modversion owcomm)" == "$OWCOMM_VERSION" ]] ||
    fail "pkg-config --modversion owcomm: $(pkg-config --modversion owcomm)," \
      "expected $OWCOMM_VERSION"
  [[ "$(pkg-config --variable=pcfiledir owcomm)" == "$prefix/$OWCOMM_LIBDIR/pkgconfig" ]] ||
    fail "pkg-config found another owcomm.pc: $(pkg-config --variable=pcfiledir owcomm)"
  flags="$(pkg-config --cflags --libs owcomm)" || fail "pkg-config --cflags --libs owcomm"
  echo "pkg-config --cflags --libs owcomm: $flags"
  case "$flags" in
    *"$OWCOMM_SRC"* | *"$OWCOMM_BUILD"*) fail "the flags name the source or build folder" ;;
  esac
  exe="$root/pkgconfig-consumer"
  mkdir -p "$root/pkgconfig-src"
  cp "$OWCOMM_CONSUMER/main.cpp" "$root/pkgconfig-src/main.cpp"
  # shellcheck disable=SC2086  # the flags are words
  "$OWCOMM_CXX" -std=c++20 -O2 $OWCOMM_SANITIZE_FLAGS "$root/pkgconfig-src/main.cpp" -o "$exe" \
    $flags || fail "compile and link with the pkg-config flags"
  check_no_tree_paths "$exe"
  "$exe" "$prefix/$OWCOMM_DATADIR/owcomm/models/owcomm_humanoid.urdf" >"$root/pkgconfig.out" ||
    fail "the pkg-config consumer exited with $?"
  check_consumer_output "$root/pkgconfig.out"
}

# The copied binary and libraries must not contain the folders' paths. Only meaningful where no
# debug information, assert() file names (no NDEBUG) or sanitizer source locations are compiled
# in (OWCOMM_STRICT_STRINGS=1); otherwise the counts are printed, not checked.
check_strings() {
  local copy="$1" f n total=0
  while IFS= read -r f; do
    n=$(grep -acF -e "$OWCOMM_SRC" -e "$OWCOMM_BUILD" "$f" || true)
    echo "  $n lines naming the source or build folder: ${f#"$copy"/}"
    total=$((total + n))
  done < <(find "$copy/$OWCOMM_BINDIR" "$copy/$OWCOMM_LIBDIR" -maxdepth 1 -type f \
    \( -name owcomm -o -name '*.a' -o -name '*.so*' \))
  if [[ "$OWCOMM_STRICT_STRINGS" == 1 ]]; then
    [[ $total -eq 0 ]] || fail "the installed binaries name the source or build folder"
    echo "strings check: no path of the source or build folder in the binaries"
  else
    echo "strings check: NOT ENFORCED (debug info, assert() or sanitizer file names in this build)"
  fi
}

# The commands run on the relocated copy, written to a script outside both trees.
write_run_script() {
  cat >"$1" <<EOF
set -eu
cd "$2"
unset OWCOMM_DATA_DIR
"$3/$OWCOMM_BINDIR/owcomm" --version | tee version.txt
grep -qxF "data: $3/$OWCOMM_DATADIR/owcomm" version.txt
"$3/$OWCOMM_BINDIR/owcomm" list > list.txt
grep -q '^push_forward_small ' list.txt
if OWCOMM_DATA_DIR="$2/nowhere" "$3/$OWCOMM_BINDIR/owcomm" list 2> env.txt; then exit 11; fi
grep -qF "not a folder: $2/nowhere/scenarios" env.txt
"$3/$OWCOMM_BINDIR/owcomm" run "$3/$OWCOMM_DATADIR/owcomm/scenarios/push_forward_small.yaml" \\
  --out "$2/run" > run.txt
EOF
  [[ -n "$OWCOMM_PYTHON" ]] || return 0
  # the installed Python package: its data beside it in the moved prefix, a short run
  cat >>"$1" <<EOF
PYTHONPATH="$3/$OWCOMM_PYTHONDIR" "$OWCOMM_PYTHON" -c '
import sys, owcomm
assert owcomm.__file__.startswith(sys.argv[1]), owcomm.__file__
assert owcomm.data_dir() == sys.argv[2], owcomm.data_dir()
r = owcomm.run(sys.argv[2] + "/scenarios/push_forward_small.yaml", overrides={"duration_s": 1.5})
print("python: dcm_est_rmse_m", r.metrics["dcm_est_rmse_m"], len(r.timeseries), "ticks")
' "$3/$OWCOMM_PYTHONDIR/owcomm" "$3/$OWCOMM_DATADIR/owcomm" > python.txt
EOF
}

mode_relocated() {
  local root copy cwd script mode rc
  root="$(realpath "$(root_dir)")"  # as /proc/self/exe will name it
  copy="$root/moved/opt/owcomm-copy"
  cwd="$root/cwd"
  rm -rf "$root/moved" "$cwd"
  mkdir -p "$copy" "$cwd"
  cp -a "$root/prefix/." "$copy/"
  check_strings "$copy"
  script="$root/relocated.sh"
  write_run_script "$script" "$cwd" "$copy"
  # a private mount namespace: tmpfs over the source folder and the build folder (needs
  # CAP_SYS_ADMIN; root in most CI containers); the mounts vanish with the process. $1, $2 are
  # the inner shell's arguments:
  # shellcheck disable=SC2016
  local hide='mount -t tmpfs none "$1" && { [ ! -d "$2" ] || mount -t tmpfs none "$2"; } &&
    [ ! -e "$1/CMakeLists.txt" ] && [ ! -e "$2/CMakeCache.txt" ]'
  if unshare -m sh -c "$hide" sh "$OWCOMM_SRC" "$OWCOMM_BUILD" 2>"$root/unshare.err"; then
    mode="unshare"
    echo "mode: unshare (tmpfs over $OWCOMM_SRC and $OWCOMM_BUILD, cwd $cwd)"
    unshare -m sh -c "$hide && exec sh \"\$3\"" sh "$OWCOMM_SRC" "$OWCOMM_BUILD" "$script" ||
      { rc=$?; cat "$cwd"/*.txt 2>/dev/null; fail "the relocated owcomm failed (exit $rc)"; }
  else
    mode="fallback"
    echo "mode: fallback, the folders stay visible: unshare -m not permitted here" \
      "($(head -c 200 "$root/unshare.err")); cwd $cwd, strings check above"
    if [[ "$OWCOMM_STRICT_STRINGS" != 1 ]]; then
      echo "SKIPPED: neither hidden folders nor an enforceable strings check in this build"
      exit 77  # SKIP_RETURN_CODE: ctest reports it as skipped, not passed
    fi
    sh "$script" ||
      { rc=$?; cat "$cwd"/*.txt 2>/dev/null; fail "the relocated owcomm failed (exit $rc)"; }
  fi
  cat "$cwd/run.txt"
  if [[ -n "$OWCOMM_PYTHON" ]]; then
    cat "$cwd/python.txt"
    grep -qE '^python: dcm_est_rmse_m [0-9.eE+-]+ 1500 ticks$' "$cwd/python.txt" ||
      fail "the installed Python package did not run"
  fi
  grep -qE '"dcm_est_rmse_m": *[0-9.eE+-]+' "$cwd/run/summary.json" ||
    fail "summary.json has no finite dcm_est_rmse_m"
  echo "relocated ($mode): owcomm list and run ok," \
    "$(grep -oE '"dcm_est_rmse_m": *[0-9.eE+-]+' "$cwd/run/summary.json")"
}

mode_cleanup() {
  if [[ -f "$OWCOMM_STATE" ]]; then
    local root
    root="$(cat "$OWCOMM_STATE")"
    [[ "$root" == */owcomm-install.* ]] && rm -rf "$root"
    rm -f "$OWCOMM_STATE"
  fi
  echo "cleaned up"
}

case "${1:-}" in
  prefix | cmake | pkgconfig | relocated | cleanup) "mode_$1" ;;
  *) fail "usage: $0 prefix|cmake|pkgconfig|relocated|cleanup" ;;
esac
