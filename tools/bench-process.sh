#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# gaitsym as a whole process: installs this build into a temporary prefix (cmake --install) and
# measures the installed gaitsym against a baseline commit's, built the same way (RelWithDebInfo,
# its build tree's binary), in interleaved runs. Prints figures and appends them to
# tests/bench/results/process-2core.csv.
# Usage: tools/bench-process.sh [BASELINE_COMMIT] (default: the commit before the run-time modules)
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
baseline=${1:-9ff9632}
work=$(mktemp -d)
trap 'git worktree remove --force "$work/baseline" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT

cmake --build build --target gaitsym bench_process >/dev/null
cmake --install build --prefix "$work/prefix" >/dev/null
git worktree add --detach "$work/baseline" "$baseline" >/dev/null 2>&1
cmake -S "$work/baseline" -B "$work/baseline/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DGAITSYM_BUILD_TESTS=OFF >/dev/null
cmake --build "$work/baseline/build" --target gaitsym >/dev/null

chimp=$repo/../shared/models/chimpanzee/model.xml
args=(--gaitsym "$work/prefix/bin/gaitsym" --baseline "$work/baseline/build/app/cli/gaitsym"
      --pendulum "$repo/tests/bench/models/pendulum.xml" --runs 20 --pairs 5
      --csv "$repo/tests/bench/results/process-2core.csv"
      --label "installed gaitsym $(git rev-parse --short HEAD) against $baseline")
[ -f "$chimp" ] && args+=(--chimpanzee "$chimp")
build/tests/bench/bench_process "${args[@]}"
