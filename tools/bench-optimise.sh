#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# gaitsym optimise: evaluations per second with 1 and 2 worker processes, and the optimiser's own
# work per generation (pagmo2, the recording pass, the output files and the checkpoint) as a
# share of the generation's time, on the bundled hopper and on a short ball model. Prints figures
# and appends them to tests/bench/results/optimise-2core.csv. Run it on a machine that is
# otherwise idle: the ratios compare the use of both cores, and the files are flushed to disk.
# Usage: tools/bench-optimise.sh [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target gaitsym bench_optimise >/dev/null
build/tests/bench/bench_optimise --gaitsym "$PWD/build/app/cli/gaitsym" \
    --example "$PWD/resources/examples/walker/hopper.xml" --rounds "${1:-3}" \
    --csv tests/bench/results/optimise-2core.csv --label "gaitsym $(git rev-parse --short HEAD)"
