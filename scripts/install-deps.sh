#!/usr/bin/env bash
# Installs the Debian 12 packages rivulet builds and tests with, only those that are absent.
# Runs apt-get as root, or through sudo when not root. Safe to run again: it does nothing
# when everything is present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libopenvdb-dev libboost-iostreams-dev libtbb-dev
  libopenexr-dev libimath-dev
  libopencolorio-dev opencolorio-tools
  libopenimageio-dev openimageio-tools
  libembree-dev
  libjemalloc-dev libyaml-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  openexr libopenvdb-tools python3-openvdb python3-openimageio
  ffmpeg fonts-dejavu-core clang-format ccache
  clang libclang-rt-14-dev
  slurm-wlm munge
  pybind11-dev python3-dev python3-pytest python3-numpy blender
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
