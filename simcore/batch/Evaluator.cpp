// SPDX-License-Identifier: GPL-3.0-or-later
// Evaluator: substitute, parse, build and run one genome, as `gaitsym -m` does, into a result.
#include "Evaluator.h"

#include "sim/Simulation.h"

#include <ode/misc.h>

#include <cmath>
#include <limits>
#include <memory>

namespace gaitsym {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

EvaluationResult failure(std::string reason, std::string message)
{
    EvaluationResult r;
    r.fitness = kNaN;
    r.endReason = std::move(reason);
    r.message = std::move(message);
    r.failed = true;
    return r;
}

// The errors of a list, one after another (the results file's message column is one line).
std::string errorText(const DiagnosticList &diagnostics)
{
    std::string text;
    for (const auto &d : diagnostics.items()) {
        if (d.severity != Severity::Error)
            continue;
        if (!text.empty())
            text += "; ";
        text += d.format();
    }
    return text;
}

SimulationOptions evaluationOptions(const EvaluatorSettings &settings)
{
    SimulationOptions options;
    options.writeNoFiles = true;
    options.allowModelPaths = settings.allowModelPaths;
    return options;
}

} // namespace

std::string endReasonKeyword(int endKind)
{
    switch (EndKind(endKind)) {
    case EndKind::Running:
        return "running";
    case EndKind::TimeLimit:
        return "time_limit";
    case EndKind::MechanicalEnergyLimit:
        return "mechanical_energy_limit";
    case EndKind::MetabolicEnergyLimit:
        return "metabolic_energy_limit";
    case EndKind::KinematicsEnd:
        return "kinematics_end";
    case EndKind::Abort:
        return "abort";
    case EndKind::NumericalFailure:
        return "numerical_failure";
    }
    return "unknown";
}

Evaluator::Evaluator(const GenomeTemplate &genomeTemplate, EvaluatorSettings settings)
    : m_template(genomeTemplate), m_settings(std::move(settings)), m_initialSeed(dRandGetSeed())
{
}

EvaluationResult Evaluator::evaluate(std::span<const double> genes,
                                     const std::function<void()> &betweenSteps) const
{
    DiagnosticList problems;
    auto substitution = m_template.substitute(genes, problems);
    if (!substitution)
        return failure("substitution_error", errorText(problems));
    ModelDescription model =
        parseModelText(substitution->text, m_template.fileName(), m_settings.parseOptions);
    if (model.diagnostics.hasErrors())
        return failure("parse_error",
                       errorText(m_template.relocated(*substitution, model.diagnostics)));

    dRandSetSeed(m_initialSeed);
    std::unique_ptr<Simulation> sim;
    try {
        sim = std::make_unique<Simulation>(model, evaluationOptions(m_settings));
    } catch (const ModelError &e) {
        return failure("build_error", errorText(m_template.relocated(*substitution, e.diagnostics())));
    } catch (const std::exception &e) {
        return failure("build_error", e.what());
    }
    if (!sim->buildError().empty())
        return failure("build_error", sim->buildError());

    try {
        while (!sim->shouldQuit()) {
            sim->step();
            if (sim->testForCatastrophe())
                break;
            if (betweenSteps && (sim->stepCount() & 255) == 0)
                betweenSteps();
        }
    } catch (const std::exception &e) {
        EvaluationResult r = failure("numerical_failure", e.what());
        r.simulationTime = sim->time();
        r.steps = sim->stepCount();
        return r;
    }

    EvaluationResult r;
    r.endReason = endReasonKeyword(int(sim->endKind()));
    r.simulationTime = sim->time();
    r.steps = sim->stepCount();
    r.mechanicalEnergy = sim->mechanicalEnergy();
    r.metabolicEnergy = sim->metabolicEnergy();
    if (sim->endKind() == EndKind::NumericalFailure) {
        r.failed = true;
        r.fitness = kNaN;
        char last[64];
        std::snprintf(last, sizeof last, "%.17g", sim->fitness());
        r.message = sim->endReason() + " (the score before it was " + last + ")";
    } else {
        r.fitness = sim->fitness();
        if (sim->endKind() == EndKind::Abort)
            r.message = sim->endReason();
    }
    for (const auto &m : sim->runMessages())
        r.message += (r.message.empty() ? "" : "; ") + m;
    return r;
}

DiagnosticList Evaluator::firstBuildDiagnostics(std::span<const double> genes,
                                                std::string *suppressedOutputs) const
{
    DiagnosticList all;
    Substitution substitution;
    ModelDescription model = m_template.parseModel(genes, m_settings.parseOptions, &substitution);
    for (const auto &d : model.diagnostics.items())
        all.add(d);
    if (model.diagnostics.hasErrors())
        return all;
    const SimulationOptions options = evaluationOptions(m_settings);
    const DiagnosticList outputs =
        m_template.relocated(substitution, modelOutputDiagnostics(model, options));
    // The notes on what the model would write are replaced by one line: a batch writes none.
    std::string asked;
    for (const auto &o : modelNamedOutputs(model, options))
        asked += (asked.empty() ? "" : ", ") + o.attribute + "=\"" + o.fileName + "\"";
    if (suppressedOutputs)
        *suppressedOutputs = asked;
    for (const auto &d : outputs.items())
        if (d.severity == Severity::Error)
            all.add(d);
    if (outputs.hasErrors())
        return all;
    dRandSetSeed(m_initialSeed);
    try {
        Simulation sim(model, options);
        if (!sim.buildError().empty())
            all.error(SourceLocation{m_template.fileName(), 0, 0}, "", "", "", sim.buildError());
    } catch (const ModelError &e) {
        const DiagnosticList problems = m_template.relocated(substitution, e.diagnostics());
        for (const auto &d : problems.items())
            all.add(d);
    } catch (const std::exception &e) {
        all.error(SourceLocation{m_template.fileName(), 0, 0}, "", "", "",
                  std::string("the model could not be built: ") + e.what());
    }
    return all;
}

} // namespace gaitsym
