#!/usr/bin/env bash
# Installs what osgPov needs (Debian 12 packages) and builds it in Release into build/.
# Shared by run.sh and test.sh; safe to run again: it installs only what is missing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(
    build-essential cmake pkg-config
    libopenscenegraph-dev openscenegraph
    libglm-dev libosmesa6-dev libegl-dev libgl-dev
    libcgal-dev libgmp-dev libmpfr-dev libfreetype-dev libpng-dev libjpeg-dev libgif-dev
    libgtest-dev nlohmann-json3-dev
    povray povray-includes povray-examples
    xvfb xauth xdotool imagemagick gnuplot-nox
    clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done
if ((${#missing[@]})); then
    echo "osgPov setup: installing ${missing[*]}"
    sudo_cmd=()
    if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
    "${sudo_cmd[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
        "${missing[@]}"
fi

jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j "$jobs"
