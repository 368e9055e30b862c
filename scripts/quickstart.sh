#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build (Release), run the main job.
# The main job is a push-recovery scenario in the MuJoCo harness: a 15 N s forward push on the
# humanoid's pelvis, the CoMM's DCM estimate next to the raw-kinematics and low-pass baselines;
# it prints the summary table and writes runs/push_forward/{timeseries.csv,summary.json,
# report.html,video.mp4} (video rendered off-screen with OSMesa, encoded H.264 by ffmpeg).
# The synthetic LIPM demo (no MuJoCo) follows, into runs/quickstart/. Last, the build is installed
# into $OWCOMM_PREFIX (default ~/.local: owcomm in ~/.local/bin, the Python package owcomm in the
# user site, docs/python.md), so `python3 -c "import owcomm"` works.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/install-deps.sh"
prefix="${OWCOMM_PREFIX:-$HOME/.local}"
"$here/scripts/build.sh" -DCMAKE_INSTALL_PREFIX="$prefix"
build_dir="${OWCOMM_BUILD_DIR:-$here/build}"
cd "$here"
"$build_dir/apps/owcomm/owcomm" run scenarios/push_forward_small.yaml --out runs/push_forward --render
out="$here/runs/quickstart"
mkdir -p "$out"
"$build_dir/apps/demo/owcomm-demo" --csv "$out/synthetic_push.csv" > "$out/synthetic_push.txt.partial"
mv "$out/synthetic_push.txt.partial" "$out/synthetic_push.txt"
cmake --install "$build_dir" >/dev/null
echo "results: $here/runs/push_forward (scenario), $out (synthetic demo)"
echo "installed into $prefix (owcomm: $prefix/bin/owcomm; Python: import owcomm)"
