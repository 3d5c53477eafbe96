#!/usr/bin/env bash
# Install the Debian packages ilamesh needs, if any is missing (no-op otherwise).
set -euo pipefail
PKGS=(build-essential cmake ninja-build pkg-config clang
      libgmsh-dev gmsh libeigen3-dev libtbb-dev libmuparser-dev nlohmann-json3-dev libcli11-dev
      libfmt-dev libtet1.5-dev libgtest-dev librapidcheck-dev libbenchmark-dev zlib1g-dev
      python3 python3-numpy python3-meshio python3-matplotlib)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
