#!/usr/bin/env bash
# Installs every Debian 12 package the build, the tests and the tools need.
set -eu
packages=(build-essential cmake clang pkg-config libcmocka-dev python3 python3-numpy python3-scipy bc gnuplot-nox libexpat1-dev valgrind binutils
          python3-dev python3-setuptools python3-pip python3-wheel python3-pytest python3-matplotlib
          python3-pandas help2man python3-rasterio python3-dask python3-distributed
          gcc-mingw-w64-x86-64 wine64 octave octave-dev)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO=sudo
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
