#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Takes docs/element-dialog.png: the hinge joint's dialog of tests/gui/data/two-body-hinge.xml,
# as tst_gui's dialogPictureForTheDocs opens it, under Xvfb. Run after a build.
set -euo pipefail
cd "$(dirname "$0")/.."
GAITSYM_DOCS_PICTURES="$PWD/docs" GAITSYM_TEST_CLASS=TestModelBuilding \
    xvfb-run -a -s "-screen 0 1400x1000x24" build/tests/gui/tst_gui dialogPictureForTheDocs
echo "wrote docs/element-dialog.png"
