#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what GaitSym needs to build, run and test on Debian 12 (bookworm), from Debian's
# packages. Uses sudo when not run as root.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
    build-essential cmake ninja-build pkg-config git
    qt6-base-dev libqt6opengl6-dev qt6-charts-dev libgl-dev libosmesa6-dev xvfb xauth
    libode-dev libeigen3-dev libassimp-dev zlib1g-dev libopenmpi-dev openmpi-bin libpagmo-dev
    clang libclang-rt-14-dev llvm-14 python3
    help2man desktop-file-utils appstream dpkg-dev file libxml2-utils shared-mime-info
)
missing=()
for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "Installing: ${missing[*]}"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
