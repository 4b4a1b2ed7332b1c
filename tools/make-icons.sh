#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Renders the application icon (packaging/icons/hicolor/scalable/apps/*.svg) into the PNGs at the
# hicolor sizes beside it. Run once after changing the SVG and commit the PNGs; the build uses the
# committed files. Needs rsvg-convert (Debian's librsvg2-bin).
set -euo pipefail
cd "$(dirname "$0")/../packaging/icons/hicolor"
svg=scalable/apps/org.gaitsym.GaitSym.svg
for size in 16 22 24 32 48 64 128 256 512; do
    mkdir -p "${size}x${size}/apps"
    rsvg-convert -w "$size" -h "$size" -o "${size}x${size}/apps/org.gaitsym.GaitSym.png" "$svg"
done
