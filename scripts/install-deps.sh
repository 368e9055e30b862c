#!/usr/bin/env bash
# Installs the Debian 12 packages this project needs, and only those that are missing.
# Runs as root, or through sudo when it is available.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev liburdfdom-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libmujoco-dev libqhull-dev libosmesa6-dev
  libmujoco-samples  # MuJoCo's sample models: humanoid.xml for the converter's tests
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev libutfcpp-dev
  libboost-dev  # Boost.Geometry (header-only): the capture region's polygon intersections
  ffmpeg gnuplot-nox
  parallel  # GNU parallel: the recipe of docs/sweeps.md, run by ctest SweepRecipeGnuParallel
  clang-tidy universal-ctags
  clang libclang-rt-14-dev ccache python3
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
  else
    echo "install-deps: missing packages (${missing[*]}) and not root, no sudo: run as root" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
