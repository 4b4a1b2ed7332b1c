#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Takes docs/gaitsym-gui.png: the main window with the bundled example after 5000 steps, under
# Xvfb. Run after a build.
set -euo pipefail
cd "$(dirname "$0")/.."
xvfb-run -a -s "-screen 0 1400x1000x24" build/app/gui/gaitsym-gui --run-steps 5000 \
    --screenshot docs/gaitsym-gui.png --quit
echo "wrote docs/gaitsym-gui.png"
