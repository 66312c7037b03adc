#!/usr/bin/env bash
# Installs what liggghts-fj needs from Debian bookworm (as root, or with sudo) and builds it
# in ./build. Idempotent: packages already present are left alone.
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(cmake g++ make liggghts libliggghts-dev libopenmpi-dev openmpi-bin
          libeigen3-dev libsuitesparse-dev catch2 libcli11-dev libvtk9-dev libplplot-dev
          plplot-driver-cairo pkg-config time nlohmann-json3-dev
          liggghts-doc python3)  # liggghts-doc: its packing tutorial is a test deck; cairo: PNG plots;
                         # time: peak memory in bench/fjpost_read.sh; python3: the tests' PNG pixel
                         # reader (tests/lib/png_pixel.py, standard library only)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  # --no-install-recommends: liggghts recommends paraview, which conflicts with libvtk9-dev
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.cmake.log 2>&1 || { cat build.cmake.log; exit 1; }
cmake --build build -j"$(nproc)" 2>&1 | tail -n 3
