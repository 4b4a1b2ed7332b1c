#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the bundled example after a build: in gaitsym-gui when there is a display, otherwise
# with the command line, writing a few frames and saying where they are.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x build/app/gui/gaitsym-gui ]; then
    exec build/app/gui/gaitsym-gui "$@"
fi
echo "No display: running the bundled example with the command line and drawing its frames."
build/app/cli/gaitsym --frames example-frames --fps 10 --size 640x360 "$@"
echo "The frames are in $PWD/example-frames/ (frame000000.png ...)."
