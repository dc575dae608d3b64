#!/usr/bin/env bash
# Installs evermap's build and run dependencies from Debian's apt, and only
# those that are missing. Safe to run any number of times; uses no network
# but apt's. Pass --fuzz to also install clang + libFuzzer.
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config ccache
  libmrpt-dev mrpt-common mrpt-apps
  libopencv-dev libceres-dev liboctomap-dev libeigen3-dev libopengv-dev
  libfftw3-dev libembree-dev libnanoflann-dev zlib1g-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
)
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang-14 libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "[evermap] setup: all ${#packages[@]} packages present" >&2
  exit 0
fi

echo "[evermap] setup: installing ${missing[*]}" >&2
sudo=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "[evermap] setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
