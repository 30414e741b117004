#!/usr/bin/env bash
# installs the Debian 12 packages humanoid-balance needs; quick when all are present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libmujoco-dev libeigen3-dev coinor-libipopt-dev libosmesa6-dev libyaml-cpp-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev libpng-dev ffmpeg
  python3-matplotlib time slurm-wlm munge libmujoco-samples libxsmm-dev libblas-dev
  pybind11-dev python3-dev python3-numpy python3-pytest chromium chromium-driver
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
