// SPDX-License-Identifier: GPL-3.0-or-later
// fuzz_loader: libFuzzer target feeding arbitrary bytes to the loader, the plausibility checks
// and the builder; a model that loads is run for up to 200 steps. Any crash, sanitizer report or hang is a finding.
#include "config/ModelDescription.h"
#include "config/Plausibility.h"
#include "sim/Simulation.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace gaitsym;
    ParseOptions options;
    options.limits.maxFileBytes = 1 << 20;
    options.limits.maxElements = 2000;
    options.limits.maxNumbersPerAttribute = 10000;
    const std::string text(reinterpret_cast<const char *>(data), size);
    ModelDescription model = parseModelText(text, "fuzz.xml", options);
    if (model.diagnostics.hasErrors())
        return 0;
    PlausibilityInputs inputs;
    inputs.meshLimits.maxFileBytes = 1 << 20;
    DiagnosticList checks;
    checkPlausibility(model, PlausibilityLimits(), inputs, checks);
    try {
        Simulation sim(model, SimulationOptions());
        for (int i = 0; i < 200 && !sim.shouldQuit(); ++i) {
            sim.step();
            if (sim.testForCatastrophe())
                break;
        }
    } catch (const ModelError &) {
    }
    return 0;
}
