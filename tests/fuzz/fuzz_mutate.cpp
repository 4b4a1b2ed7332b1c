// SPDX-License-Identifier: GPL-3.0-or-later
// fuzz_mutate: libFuzzer target that mutates valid models attribute by attribute (see
// ModelMutator.h) and runs each mutated model that loads for up to 300 steps or a quarter of a
// second. Any crash, sanitizer report or hang is a finding.
#include "ModelMutator.h"

#include "config/ModelDescription.h"
#include "sim/Simulation.h"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace gaitsym;
    const std::string text = fuzz::mutatedModel(data, size);
    // To see what a finding does: GAITSYM_FUZZ_PRINT_MODEL=1 fuzz_replay_mutate FILE.
    static const bool print = std::getenv("GAITSYM_FUZZ_PRINT_MODEL") != nullptr;
    if (print)
        std::fprintf(stderr, "%s", text.c_str());
    ParseOptions options;
    options.limits.maxFileBytes = 1 << 20;
    options.limits.maxElements = 2000;
    options.limits.maxNumbersPerAttribute = 10000;
    ModelDescription model = parseModelText(text, "fuzz.xml", options);
    if (model.diagnostics.hasErrors())
        return 0;
    const auto start = std::chrono::steady_clock::now();
    try {
        Simulation sim(model, SimulationOptions());
        for (int i = 0; i < 300 && !sim.shouldQuit(); ++i) {
            sim.step();
            if (sim.testForCatastrophe())
                break;
            if (std::chrono::steady_clock::now() - start > std::chrono::milliseconds(250))
                break;
        }
    } catch (const ModelError &) {
    }
    return 0;
}
