#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The whole test suite: installs dependencies, builds the normal (GCC) tree and the clang
# AddressSanitizer/UndefinedBehaviorSanitizer tree, and runs CTest in both; builds and checks the
# .deb from the normal tree. Prints how long each phase took. Exits non-zero if anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=$(nproc)
phase_start=$(date +%s)
phase() {
    local now; now=$(date +%s)
    echo "=== phase '$1' took $((now - phase_start)) s"
    phase_start=$now
}

./tools/install-deps.sh
phase "install dependencies"

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build build -j "$JOBS"
phase "build (gcc)"

ctest --test-dir build --output-on-failure -j "$JOBS"
phase "tests (gcc)"

# The .deb from build/, unpacked into a temporary root and run from there (tools/check-package.sh).
./tools/check-package.sh build
phase "package (deb from build/)"

CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DGAITSYM_SANITIZE=ON > /dev/null
cmake --build build-asan -j "$JOBS"
phase "build (clang, ASan+UBSan)"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
# clang's runtime looks for an unversioned llvm-symbolizer; Debian installs it under LLVM's folder.
for s in /usr/lib/llvm-14/bin/llvm-symbolizer /usr/bin/llvm-symbolizer-14; do
    if [ -x "$s" ]; then export ASAN_SYMBOLIZER_PATH="$s"; break; fi
done
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
# Mesa's shader disk cache writes new shaders from a thread of its own that is still at work
# when a short drawing run exits, and LeakSanitizer's thread tracer crashes on it (signal 11 in
# the tracer, not a finding in our code); the sanitizer run tests our code, not Mesa's cache.
export MESA_SHADER_CACHE_DISABLE=true
ctest --test-dir build-asan --output-on-failure -j "$JOBS"
phase "tests (clang, ASan+UBSan)"

# A fuzz target, reproducibly: a fixed seed, a copy of its committed corpus (so that new inputs
# stay out of the tree) and a fixed number of runs. Arguments: target, corpus, runs, max_len.
repo=$PWD
fuzz() {
    local work
    work=$(mktemp -d)
    cp -r "tests/fuzz/corpus/$2" "$work/corpus"
    (cd "$work" && "$repo/build-asan/tests/fuzz/$1" -seed=1 -runs="$3" -max_len="$4" \
        -timeout=30 -print_final_stats=1 corpus > fuzz.log 2>&1) || {
        echo "$1 found a problem:"; tail -60 "$work/fuzz.log"; exit 1; }
    grep -E "^Done|stat::number_of_executed_units" "$work/fuzz.log" || true
    rm -rf "$work"
    phase "fuzz ($2, $3 runs)"
}

# The loader target: arbitrary bytes as a model file (70 to 110 s on this machine; simcore
# carries libFuzzer's coverage in this tree, so more inputs load and are simulated than blind
# mutation reaches, and each run costs more).
fuzz fuzz_loader loader 42000 65536

# The mutation target: valid models (tests/fuzz/seeds/ and the bundled examples) mutated
# attribute by attribute and run for up to 300 steps (70 to 100 s here).
fuzz fuzz_mutate mutate 1100 4096
