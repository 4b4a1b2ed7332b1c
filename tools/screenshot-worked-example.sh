#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Takes docs/worked-1-meshes.png … docs/worked-5-running.png: the window after each step of
# docs/gui.md's worked example, as tst_gui's TestWorkedExample does the steps, under Xvfb.
# Run after a build.
set -euo pipefail
cd "$(dirname "$0")/.."
GAITSYM_WORKED_EXAMPLE_PICTURES="$PWD/docs" GAITSYM_TEST_CLASS=TestWorkedExample \
    xvfb-run -a -s "-screen 0 1600x1200x24" build/tests/gui/tst_gui
ls -l docs/worked-*.png
