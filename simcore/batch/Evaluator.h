// SPDX-License-Identifier: GPL-3.0-or-later
// Evaluator: one genome of a batch, from template to score. The template's placeholders were
// found once; per genome the evaluator substitutes, parses, builds and runs the same Simulation
// the command line runs, writing no file of any kind, and turns every way a row can fail into a
// result with an end reason and a message rather than an exception or a line on stderr.
#pragma once

#include "GenomeTemplate.h"

#include "config/ModelDescription.h"

#include <functional>
#include <span>
#include <string>

namespace gaitsym {

// What a row of a batch gives. `endReason` is a short keyword (time_limit, abort, parse_error,
// ...; docs/batch.md lists them); `message` the long text, empty when there is nothing to say.
struct EvaluationResult {
    double fitness = 0;
    std::string endReason;
    double simulationTime = 0;
    long long steps = 0;
    double mechanicalEnergy = 0;
    double metabolicEnergy = 0;
    std::string message;
    bool failed = false; // fitness is NaN: the row did not give a usable score
};

struct EvaluatorSettings {
    ParseOptions parseOptions;
    bool allowModelPaths = false;
};

class Evaluator {
public:
    // Keeps a reference to the template, which must outlive the evaluator.
    Evaluator(const GenomeTemplate &genomeTemplate, EvaluatorSettings settings);

    // Substitutes, parses, builds and runs one genome. `betweenSteps`, when given, is called
    // every 256 steps (the MPI coordinator serves its ranks from it while it evaluates).
    // Every evaluation starts ODE's random number generator from the seed a fresh process
    // starts with, so a genome's score does not depend on what the process evaluated before.
    EvaluationResult evaluate(std::span<const double> genes,
                              const std::function<void()> &betweenSteps = {}) const;

    // The diagnostics of the template filled in with `genes` (parse, model-named outputs and
    // build), located in the template, for the batch to print once before it starts; and
    // whether the template asks for outputs a batch does not write.
    DiagnosticList firstBuildDiagnostics(std::span<const double> genes,
                                         std::string *suppressedOutputs) const;

private:
    const GenomeTemplate &m_template;
    EvaluatorSettings m_settings;
    unsigned long m_initialSeed;
};

// The keyword for a Simulation's end (time_limit, mechanical_energy_limit, ...).
std::string endReasonKeyword(int endKind);

} // namespace gaitsym
