// SPDX-License-Identifier: GPL-3.0-or-later
// gaitsym: runs a GaitSym model from the command line, with GaitSym 2014's options.
#include "BatchCommand.h"
#include "CommandLine.h"
#include "FrameOutput.h"
#include "OptimiseCommand.h"

#include "batch/GenomeFile.h"
#include "batch/GenomeTemplate.h"
#include "config/ModelDescription.h"
#include "config/StringGrammar.h"
#include "io/InstallLayout.h"
#include "io/KinematicsFile.h"
#include "sim/Simulation.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QtGlobal>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <iostream>
#include <set>

#include <unistd.h>

#ifndef GAITSYM_VERSION
#define GAITSYM_VERSION "0"
#endif
#ifndef GAITSYM_ODE_VERSION
#define GAITSYM_ODE_VERSION "unknown"
#endif

using namespace gaitsym;

namespace {

// Set by SIGINT/SIGTERM; the run loop ends at the next step, with every file complete.
volatile std::sig_atomic_t gInterrupt = 0;
extern "C" void onInterrupt(int signal)
{
    gInterrupt = signal;
}

std::string bundledExample()
{
    // In the data folder beside the executable: installed, or the build tree's link to the
    // source's examples.
    return dataFilePath("examples/walker/hopper.xml");
}

bool writeScore(const std::string &path, double score, std::string &message)
{
    // Little-endian 8-byte double, written to a temporary file and renamed into place.
    unsigned char bytes[8];
    std::uint64_t bits;
    std::memcpy(&bits, &score, 8);
    for (int i = 0; i < 8; ++i)
        bytes[i] = static_cast<unsigned char>(bits >> (8 * i));
    QSaveFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(reinterpret_cast<const char *>(bytes), 8) != 8 || !file.commit()) {
        message = file.errorString().toStdString();
        return false;
    }
    return true;
}

QJsonValue jsonNumber(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

// The run summary as JSON, so that a number in a paper can be traced to the run that made it.
// Qt writes an object's keys in sorted order and numbers in their shortest exact form.
QByteArray fileSha256(const std::string &path)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QCryptographicHash::hash(file.readAll(), QCryptographicHash::Sha256).toHex();
}

// The genome a template was filled in from, for the summary (null without one).
QJsonValue genomeSummary(const std::string &path, const Genome *genome)
{
    if (!genome)
        return QJsonValue::Null;
    QJsonArray values;
    for (double v : genome->values)
        values.append(jsonNumber(v));
    return QJsonObject{
        {"path", QFileInfo(QString::fromStdString(path)).absoluteFilePath()},
        {"sha256", QString::fromLatin1(fileSha256(path))},
        {"type", genome->type},
        {"values", values}};
}

bool writeSummary(const std::string &path, const Simulation &sim, const std::string &modelPath,
                  const QJsonValue &genome, const std::vector<std::string> &arguments,
                  double score, const std::string &reason, std::string &message)
{
    const QByteArray digest = fileSha256(modelPath);
    QString commandLine = "gaitsym";
    for (const auto &a : arguments)
        commandLine += " " + QString::fromStdString(a);
    QJsonArray corrections;
    for (const auto &name : sim.description().corrections.names())
        corrections.append(QString::fromStdString(name));
    QJsonArray targets;
    for (const auto &t : sim.dataTargets())
        targets.append(QJsonObject{{"id", QString::fromStdString(t->id())},
                                   {"type", t->typeName()},
                                   {"score", jsonNumber(t->totalScore())}});
    const QJsonObject summary{
        {"program_version", GAITSYM_VERSION},
        {"ode_version", GAITSYM_ODE_VERSION},
        {"model_path", QFileInfo(QString::fromStdString(modelPath)).absoluteFilePath()},
        {"model_sha256", QString::fromLatin1(digest)},
        {"command_line", commandLine},
        {"genome", genome},
        {"corrections", corrections},
        {"score", jsonNumber(score)},
        {"end_reason", QString::fromStdString(reason)},
        {"numerical_failure", sim.endKind() == EndKind::NumericalFailure},
        {"sim_time", jsonNumber(sim.time())},
        {"steps", double(sim.stepCount())},
        {"mechanical_energy", jsonNumber(sim.mechanicalEnergy())},
        {"metabolic_energy", jsonNumber(sim.metabolicEnergy())},
        {"targets", targets}};
    const QByteArray bytes = QJsonDocument(summary).toJson(QJsonDocument::Indented);
    QSaveFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        message = file.errorString().toStdString();
        return false;
    }
    return true;
}

// The progress line of a run on a terminal: simulated time against the limit, steps per second
// and the time left, rewritten in place at most five times a second once the run has lasted a
// second, and erased before anything else is printed.
class ProgressLine {
public:
    explicit ProgressLine(bool enabled) : m_enabled(enabled) {}

    void update(const Simulation &sim, const FrameOutput *frames)
    {
        if (!m_enabled)
            return;
        const auto now = std::chrono::steady_clock::now();
        const double elapsed = std::chrono::duration<double>(now - m_start).count();
        if (elapsed < 1 || std::chrono::duration<double>(now - m_last).count() < 0.2)
            return;
        m_last = now;
        const double t = sim.time(), limit = sim.timeLimit();
        char line[256];
        int n = std::snprintf(line, sizeof line, "\r\033[Kgaitsym: t = %.3f", t);
        if (limit > 0)
            n += std::snprintf(line + n, sizeof line - size_t(n), " of %.3f", limit);
        n += std::snprintf(line + n, sizeof line - size_t(n), " s, %.0f steps/s",
                           double(sim.stepCount() - m_firstStep) / elapsed);
        const double done = t - m_startTime;
        if (limit > 0 && done > 0)
            n += std::snprintf(line + n, sizeof line - size_t(n), ", %.0f s left",
                               std::max(0.0, (limit - t) / done * elapsed));
        if (frames && frames->framesExpected() > 0)
            std::snprintf(line + n, sizeof line - size_t(n), ", frame %d of %lld",
                          frames->framesWritten(), frames->framesExpected());
        std::fputs(line, stderr);
        m_shown = true;
    }
    void start(const Simulation &sim)
    {
        m_start = m_last = std::chrono::steady_clock::now();
        m_firstStep = sim.stepCount();
        m_startTime = sim.time();
    }
    void erase()
    {
        if (m_shown)
            std::fputs("\r\033[K", stderr);
        m_shown = false;
    }

private:
    bool m_enabled;
    bool m_shown = false;
    std::chrono::steady_clock::time_point m_start, m_last;
    long long m_firstStep = 0;
    double m_startTime = 0;
};

void printXmlTrace(const ModelDescription &model)
{
    for (const auto &e : model.document.elements) {
        std::cerr << "cur->name " << e.name << "\n";
        for (const auto &a : e.attributes)
            std::cerr << a.name << "=\"" << a.value << "\"\n";
    }
}

void printCentreOfMass(const Simulation &sim)
{
    double mass = 0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
    for (const auto &b : sim.bodies()) {
        mass += b->mass();
        p += b->mass() * b->position();
        v += b->mass() * b->linearVelocity();
    }
    if (mass > 0) {
        p /= mass;
        v /= mass;
    }
    std::fprintf(stderr, "Time %.17g Mass %.17g CM %.17g %.17g %.17g %.17g %.17g %.17g\n",
                 sim.time(), mass, p.x(), p.y(), p.z(), v.x(), v.y(), v.z());
}

void printContacts(const Simulation &sim)
{
    for (const auto &g : sim.geoms()) {
        for (const Contact *c : g->contacts()) {
            std::fprintf(stderr, "Time %.17g Geom %s %s %s %.17g %.17g %.17g %.17g %.17g %.17g\n",
                         sim.time(), g->id().c_str(),
                         c->body1 ? c->body1->id().c_str() : "Static_Environment",
                         c->body2 ? c->body2->id().c_str() : "Static_Environment", c->position.x(),
                         c->position.y(), c->position.z(), c->feedback.f1[0], c->feedback.f1[1],
                         c->feedback.f1[2]);
        }
    }
}

} // namespace

int main(int argc, char **argv)
{
    std::vector<std::string> arguments(argv + 1, argv + argc);
    if (!arguments.empty() && arguments[0] == "batch")
        return runBatchCommand({arguments.begin() + 1, arguments.end()});
    if (!arguments.empty() && (arguments[0] == "optimise" || arguments[0] == "optimize"))
        return runOptimiseCommand({arguments.begin() + 1, arguments.end()});
    CommandLineResult command = parseCommandLine(arguments);
    if (command.action == CommandLineResult::Help) {
        std::cout << helpText();
        return 0;
    }
    if (command.action == CommandLineResult::Version) {
        std::cout << "gaitsym " GAITSYM_VERSION " (ODE " GAITSYM_ODE_VERSION ", Qt " << qVersion()
                  << ", Eigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "."
                  << EIGEN_MINOR_VERSION << ")\n";
        return 0;
    }
    if (command.action == CommandLineResult::Error) {
        std::cerr << "gaitsym: error: " << command.message << "\n";
        return 1;
    }
    CommandLineOptions &o = command.options;
    if (o.quiet) {
        if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr))
            return 1;
    }
    for (const auto &w : command.warnings)
        std::cerr << "gaitsym: warning: " << w << "\n";
    auto has = [&](int level) {
        return std::find(o.debugLevels.begin(), o.debugLevels.end(), level) != o.debugLevels.end();
    };

    if (o.configFile.empty()) {
        o.configFile = bundledExample();
        if (!o.check)
            std::cerr << "gaitsym: running the bundled example " << o.configFile
                      << " (give a model with -c FILE)\n";
    }
    ParseOptions parseOptions;
    parseOptions.limits = o.limits;
    parseOptions.meshLimits = o.meshLimits;
    parseOptions.newStyleInputs = o.newStyleInputs;
    parseOptions.graphicsRoot = o.graphicsRoot;
    parseOptions.sanityTolerance = o.sanityTolerance;
    parseOptions.corrections = o.corrections;
    // A genome template is filled in from its genome, then read as the model; the model's
    // diagnostics are located in the template.
    ModelDescription model;
    std::optional<Genome> genome;
    GenomeTemplate genomeTemplate;
    Substitution substitution;
    // Later diagnostics (plausibility, outputs, build) moved from the filled-in text to the
    // template.
    auto located = [&](const DiagnosticList &d) {
        return genome ? genomeTemplate.relocated(substitution, d) : d;
    };
    if (!o.genomeFile.empty()) {
        DiagnosticList inputs;
        genomeTemplate = GenomeTemplate::readFile(o.configFile, o.limits, inputs);
        genome = readGenomeFile(o.genomeFile, inputs);
        if (o.strict)
            inputs.promoteWarnings();
        std::cerr << inputs.formatAll();
        if (inputs.hasErrors()) {
            std::cerr << "gaitsym: " << o.configFile << " with " << o.genomeFile << ": "
                      << inputs.errorCount()
                      << " error(s) in the genome template or the genome; the model was not "
                         "run\n";
            return 1;
        }
        model = genomeTemplate.parseModel(genome->values, parseOptions, &substitution);
    } else {
        model = parseModelFile(o.configFile, parseOptions);
    }
    if (has(int(DebugLevel::Xml)))
        printXmlTrace(model);
    // The plausibility checks run in --check only: a plain run pays nothing for them.
    if (o.check && !model.diagnostics.hasErrors()) {
        PlausibilityInputs inputs;
        inputs.ignored = o.ignoredWarnings;
        inputs.graphicsRoot = o.graphicsRoot;
        inputs.meshLimits = o.meshLimits;
        DiagnosticList plausibility;
        checkPlausibility(model, o.plausibility, inputs, plausibility);
        const DiagnosticList relocated = located(plausibility);
        for (const auto &d : relocated.items())
            model.diagnostics.add(d);
    }
    if (o.strict)
        model.diagnostics.promoteWarnings();
    std::cerr << model.diagnostics.formatAll();
    if (model.diagnostics.hasErrors()) {
        std::cerr << "gaitsym: " << o.configFile << ": " << model.diagnostics.errorCount()
                  << " error(s), " << model.diagnostics.warningCount() << " warning(s), "
                  << model.diagnostics.noteCount() << " note(s); the model was not run\n";
        return 1;
    }
    SimulationOptions simOptions;
    simOptions.kinematicsOutput = o.kinematicsOutput;
    simOptions.kinematicsStride = o.displaySkip;
    // Replayed kinematics: GLOBAL InputKinematicsFile overrides -J.
    const std::string replay = model.global.inputKinematicsFile.empty()
                                   ? o.kinematicsInput
                                   : model.global.inputKinematicsFile;
    if (!replay.empty()) {
        std::vector<std::string> ids;
        for (const auto &b : model.bodies)
            ids.push_back(b.id);
        std::sort(ids.begin(), ids.end());
        DiagnosticList problems;
        auto record = std::make_shared<KinematicsRecord>(readKinematicsFile(replay, ids, problems));
        if (problems.hasErrors()) {
            std::cerr << problems.formatAll();
            return 1;
        }
        simOptions.kinematicsInput = record;
    }
    simOptions.outputDirectory = o.outputDirectory;
    simOptions.modelState = o.modelState;
    simOptions.modelStateNamedByUser = o.modelStateNamedByUser;
    simOptions.allowModelPaths = o.allowModelPaths;
    // A model that names files outside the output folder is refused before any file or folder
    // is made.
    const DiagnosticList outputs = located(modelOutputDiagnostics(model, simOptions));
    if (outputs.hasErrors()) {
        std::cerr << outputs.formatAll() << "gaitsym: " << o.configFile
                  << ": the model names files to write outside the output folder; it was not "
                     "run\n";
        return 1;
    }
    if (!o.outputDirectory.empty() && !QDir().mkpath(QString::fromStdString(o.outputDirectory))) {
        std::cerr << "gaitsym: error: cannot create the output folder " << o.outputDirectory
                  << "\n";
        return 1;
    }
    simOptions.simulationTimeLimit = o.simulationTimeLimit;
    simOptions.continueTime = o.continueTime;
    std::unique_ptr<Simulation> sim;
    try {
        sim = std::make_unique<Simulation>(model, simOptions);
    } catch (const ModelError &e) {
        std::cerr << located(e.diagnostics()).formatAll();
        return 1;
    } catch (const std::exception &e) {
        std::cerr << "gaitsym: error: the model could not be built: " << e.what() << "\n";
        return 1;
    }
    if (!sim->buildError().empty()) {
        std::cerr << "gaitsym: error: " << sim->buildError() << "\n";
        return 1;
    }
    if (o.check) {
        std::cerr << outputs.formatAll();
        std::cout << o.configFile << ": OK: " << model.bodies.size() << " bodies, "
                  << model.joints.size() << " joints, " << model.geoms.size() << " geoms, "
                  << model.reporters.size() << " reporters; " << model.diagnostics.warningCount()
                  << " warning(s), " << model.diagnostics.noteCount() + outputs.noteCount()
                  << " note(s); corrections: "
                  << model.corrections.displayText() << "\n";
        return 0;
    }
    if ((sim->global().outputModelStateAtCycle >= 0 || o.modelState.atCycle >= 0) &&
        sim->cycleTime() <= 0)
        std::cerr << "gaitsym: warning: the model state at a cycle count needs a Cyclic, BoxCar or "
                     "StackedBoxCar driver, and this model has none; it will not be written\n";
    std::set<std::string> dumped;
    for (const auto &name : o.outputNames) {
        if (!dumped.insert(name).second)
            continue;
        std::string error;
        if (sim->enableDump(name, &error).empty() && error.empty())
            std::cerr << "gaitsym: warning: -on " << name
                      << ": no element that can be dumped has this ID\n";
        if (!error.empty()) {
            std::cerr << "gaitsym: error: " << error << "\n";
            return 1;
        }
    }

    std::unique_ptr<FrameOutput> frames;
    std::string frameError;
    if (o.frames.wanted()) {
        frames = FrameOutput::start(*sim, o.frames, o.graphicsRoot, frameError);
        if (!frames) {
            std::cerr << "gaitsym: error: " << frameError << "\n";
            return 1;
        }
        std::cerr << frames->diagnostics().formatAll();
        if (!frames->update(frameError)) {
            std::cerr << "gaitsym: error: " << frameError << "\n";
            return 1;
        }
    }

    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpuStart = std::clock();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    bool wallClockLimit = false;
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    ProgressLine progress(isatty(2) && !o.quiet);
    progress.start(*sim);
    while (!sim->shouldQuit() && !gInterrupt) {
        sim->step();
        if (has(int(DebugLevel::CentreOfMass) + 100))
            printCentreOfMass(*sim);
        if (has(int(DebugLevel::Contact)))
            printContacts(*sim);
        if (frames && !frames->update(frameError))
            break;
        if (sim->testForCatastrophe())
            break;
        if (o.runTimeLimit > 0 && (sim->stepCount() & 1023) == 0 && elapsed() > o.runTimeLimit) {
            wallClockLimit = true;
            break;
        }
        if ((sim->stepCount() & 255) == 0)
            progress.update(*sim, frames.get());
    }
    progress.erase();
    const double simulationSeconds = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    bool framesOk = frameError.empty();
    if (frames && framesOk)
        framesOk = frames->finish(frameError);
    if (!framesOk)
        std::cerr << "gaitsym: error: " << frameError << "\n";
    else if (frames && !o.frames.framesFolder.empty())
        std::cerr << "gaitsym: wrote " << frames->framesWritten() << " frames to "
                  << o.frames.framesFolder << "\n";
    sim->flushDumps();
    for (const auto &e : sim->dumpErrors())
        std::cerr << "gaitsym: error: writing the dump file " << e << "\n";
    for (const auto &m : sim->runMessages())
        std::cerr << "gaitsym: warning: " << m << "\n";
    std::string reason = gInterrupt       ? "interrupted"
                         : wallClockLimit ? "run time limit (-r)"
                                          : sim->endReason();
    if ((sim->endKind() == EndKind::Abort || sim->endKind() == EndKind::NumericalFailure) &&
        !gInterrupt)
        std::cerr << reason << "\n";

    const double score = sim->fitness();
    std::string scoreMessage;
    bool scoreOk = true;
    const std::clock_t ioStart = std::clock();
    // An interrupted run writes no score: it did not reach an end a caller could use.
    if (!o.scoreFile.empty() && !gInterrupt) {
        std::string path = o.scoreFile;
        if (!o.outputDirectory.empty() && path[0] != '/')
            path = o.outputDirectory + "/" + path;
        scoreOk = writeScore(path, score, scoreMessage);
        if (!scoreOk)
            std::cerr << "gaitsym: error: cannot write the score file " << path << ": "
                      << scoreMessage << "\n";
    }
    if (!o.summaryFile.empty()) {
        std::string path = o.summaryFile;
        if (!o.outputDirectory.empty() && path[0] != '/')
            path = o.outputDirectory + "/" + path;
        std::string message;
        if (!writeSummary(path, *sim, o.configFile,
                          genomeSummary(o.genomeFile, genome ? &*genome : nullptr), arguments,
                          score, reason, message)) {
            std::cerr << "gaitsym: error: cannot write the summary " << path << ": " << message
                      << "\n";
            scoreOk = false;
        }
    }
    const double ioSeconds = double(std::clock() - ioStart) / CLOCKS_PER_SEC;
    std::fprintf(stderr,
                 "Simulation Time: %.17g Steps: %lld Score: %.17g Mechanical Energy: %.17g "
                 "Metabolic Energy: %.17g End: %s CPUTimeSimulation: %.6g CPUTimeIO: %.6g\n",
                 sim->time(), sim->stepCount(), score, sim->mechanicalEnergy(),
                 sim->metabolicEnergy(), reason.c_str(), simulationSeconds, ioSeconds);
    if (gInterrupt)
        return 128 + gInterrupt; // 130 for SIGINT, 143 for SIGTERM, as shells expect
    return scoreOk && framesOk && sim->dumpErrors().empty() ? 0 : 1;
}
