#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# gaitsym batch: evaluations per second of the bundled example with 1 and 2 worker processes and
# 1 and 2 MPI ranks, and the share of an evaluation spent substituting, parsing and building.
# Prints figures and appends them to tests/bench/results/batch-2core.csv. Run it on a machine
# that is otherwise idle: the ratios compare the use of both cores.
# Usage: tools/bench-batch.sh [ROWS] [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target gaitsym bench_batch >/dev/null
build/tests/bench/bench_batch --gaitsym "$PWD/build/app/cli/gaitsym" \
    --example "$PWD/resources/examples/walker/hopper.xml" --rows "${1:-16}" --rounds "${2:-3}" \
    --csv tests/bench/results/batch-2core.csv --label "gaitsym $(git rev-parse --short HEAD)"
