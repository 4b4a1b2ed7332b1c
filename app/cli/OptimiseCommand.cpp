// SPDX-License-Identifier: GPL-3.0-or-later
// OptimiseCommand: the options of `gaitsym optimise`, its output folder (convergence log,
// each generation's best genome and model, the checkpoint), resuming, progress and signals.
// The algorithm itself is pagmo2's, in the run-time module libgaitsym-optimise.so
// (OptimiserApi.h); its genomes are scored over the batch's worker processes.
#include "OptimiseCommand.h"

#include "BatchCommand.h"
#include "CommandLine.h"
#include "OptimiseFolder.h"

#include "batch/BatchWork.h"
#include "batch/GenomeFile.h"
#include "batch/GenomeTemplate.h"
#include "batch/MpiBatch.h"
#include "batch/OptimiserApi.h"
#include "batch/ResultsFile.h"
#include "io/RuntimeModule.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStringList>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

namespace gaitsym {

namespace {

volatile std::sig_atomic_t gOptimiseStop = 0;
extern "C" void onOptimiseSignal(int signal)
{
    gOptimiseStop = signal;
}

struct OptimiseOptions {
    CommandLineOptions model; // -c, --corrections, --allow-model-paths, limits, -g, -N
    std::string genome;
    std::string algorithm;
    std::string outputDir;
    std::string resumeDir;
    std::vector<std::pair<std::string, std::string>> algorithmOptions;
    int populationSize = 32;
    int generations = 100;
    unsigned seed = 1;
    int jobs = 0;
    // Which were given (a resume takes the others from the checkpoint).
    bool populationSizeGiven = false, seedGiven = false, jobsGiven = false;
};

enum class Parsed { Run, Help, Error };

bool readWhole(const std::string &text, long low, long high, long &value)
{
    char *end = nullptr;
    errno = 0;
    const long n = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end || errno || n < low || n > high)
        return false;
    value = n;
    return true;
}

Parsed parseOptimiseOptions(const std::vector<std::string> &args, OptimiseOptions &options,
                            std::string &message)
{
    std::vector<std::string> forwarded;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&](std::string &to) {
            if (i + 1 >= args.size())
                return false;
            to = args[++i];
            return true;
        };
        auto whole = [&](long low, long high, const char *what, long &to) {
            std::string text;
            if (value(text) && readWhole(text, low, high, to))
                return true;
            message = a + " needs " + what + " (" + std::to_string(low) + " to " +
                      std::to_string(high) + ")";
            return false;
        };
        long n = 0;
        bool takesValue = false;
        if (a == "-h" || a == "--help")
            return Parsed::Help;
        if (a == "--genome") {
            if (!value(options.genome)) {
                message = "--genome needs the start genome file (GaitSym's genome format: its "
                          "values start the search, its bounds bound it)";
                return Parsed::Error;
            }
        } else if (a == "--algorithm") {
            if (!value(options.algorithm)) {
                message = "--algorithm needs an algorithm: cmaes, de, sga or pso";
                return Parsed::Error;
            }
        } else if (a == "--output-dir") {
            if (!value(options.outputDir)) {
                message = "--output-dir needs the folder to write the run into";
                return Parsed::Error;
            }
        } else if (a == "--resume") {
            if (!value(options.resumeDir)) {
                message = "--resume needs the output folder of the run to continue";
                return Parsed::Error;
            }
        } else if (a == "--algorithm-option") {
            std::string text;
            const size_t equals = value(text) ? text.find('=') : std::string::npos;
            if (equals == std::string::npos || equals == 0) {
                message = "--algorithm-option needs KEY=VALUE (docs/optimise.md lists each "
                          "algorithm's keys)";
                return Parsed::Error;
            }
            options.algorithmOptions.emplace_back(text.substr(0, equals), text.substr(equals + 1));
        } else if (a == "--population-size") {
            if (!whole(2, 1000000, "a population size", n))
                return Parsed::Error;
            options.populationSize = int(n);
            options.populationSizeGiven = true;
        } else if (a == "--generations") {
            if (!whole(0, 100000000, "a number of generations", n))
                return Parsed::Error;
            options.generations = int(n);
        } else if (a == "--seed") {
            if (!whole(0, 4294967295L, "a seed", n))
                return Parsed::Error;
            options.seed = unsigned(n);
            options.seedGiven = true;
        } else if (a == "--jobs" || a == "-j") {
            if (!whole(1, 4096, "a number of worker processes", n))
                return Parsed::Error;
            options.jobs = int(n);
            options.jobsGiven = true;
        } else if (isForwardedOption(a, &takesValue)) {
            forwarded.push_back(a);
            if (takesValue && i + 1 < args.size())
                forwarded.push_back(args[++i]);
        } else if (!a.empty() && a[0] == '-') {
            message =
                "gaitsym optimise has no option " + a + " (gaitsym optimise --help lists them)";
            return Parsed::Error;
        } else {
            message = "gaitsym optimise takes no plain argument (" + a +
                      "): give the template with -c TEMPLATE.xml";
            return Parsed::Error;
        }
    }
    CommandLineResult plain = parseCommandLine(forwarded);
    if (plain.action == CommandLineResult::Error) {
        message = plain.message;
        return Parsed::Error;
    }
    options.model = plain.options;
    if (!options.resumeDir.empty() && !options.outputDir.empty() &&
        QFileInfo(QString::fromStdString(options.resumeDir)).absoluteFilePath() !=
            QFileInfo(QString::fromStdString(options.outputDir)).absoluteFilePath()) {
        message = "--resume continues the run in its own folder: give --resume DIR without "
                  "--output-dir, or the same folder to both";
        return Parsed::Error;
    }
    if (options.resumeDir.empty()) {
        if (options.model.configFile.empty()) {
            message = "gaitsym optimise needs a genome template (-c TEMPLATE.xml)";
            return Parsed::Error;
        }
        if (options.genome.empty()) {
            message = "gaitsym optimise needs a start genome (--genome START.txt: its values "
                      "seed the first individual, its bounds bound the search)";
            return Parsed::Error;
        }
        if (options.algorithm.empty()) {
            message = "gaitsym optimise needs an algorithm (--algorithm cmaes, de, sga or pso)";
            return Parsed::Error;
        }
        if (options.outputDir.empty()) {
            message = "gaitsym optimise needs an output folder (--output-dir DIR)";
            return Parsed::Error;
        }
    }
    if (options.jobs == 0)
        options.jobs = availableCores();
    return Parsed::Run;
}

// The mean of scores that may include kFailedScore, without overflowing.
double meanOf(const std::vector<double> &v)
{
    double mean = 0;
    for (size_t i = 0; i < v.size(); ++i)
        mean += (v[i] - mean) / double(i + 1);
    return mean;
}

// The run's progress: a line a generation on stderr.
struct Progress {
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    long long evaluationsAtStart = 0;
    int generationAtStart = 0;
    double seconds() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
};

class OptimiseRun {
public:
    // Under MPI, `mpi` is rank 0's session: genomes are scored over the ranks.
    OptimiseRun(const OptimiseOptions &options, const MpiSession *mpi)
        : m_options(options), m_mpi(mpi)
    {
    }
    int run();

private:
    int generations();
    bool prepare(std::string &error);
    bool scoreMany(const std::vector<std::vector<double>> &genomes, std::vector<double> &scores);
    double scoreOne(const std::vector<double> &genome);
    void record(const std::vector<double> &genome, const EvaluationResult &result);
    bool finishGeneration(std::string &error);

    OptimiseOptions m_options;
    const MpiSession *m_mpi;
    MpiRounds m_rounds; // the ranks waiting between generations
    std::string m_dir;
    RunState m_state;
    std::optional<GenomeTemplate> m_template;
    std::optional<Genome> m_genome;
    std::optional<Evaluator> m_evaluator;
    std::optional<WorkerProcesses> m_workers; // kept from one generation to the next
    std::unique_ptr<Optimiser> m_optimiser;
    std::string m_evaluationError;
    std::string m_firstFailure;
    double m_evaluationSeconds = 0; // in this process: scoring, over the workers or not
    double m_stateAtResume = 0;     // elapsed_s when this process started
};

double OptimiseRun::scoreOne(const std::vector<double> &genome)
{
    const auto t0 = std::chrono::steady_clock::now();
    const EvaluationResult r = m_evaluator->evaluate(genome);
    ++m_state.misses;
    record(genome, r);
    m_evaluationSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r.failed ? std::nan("") : r.fitness;
}

void OptimiseRun::record(const std::vector<double> &genome, const EvaluationResult &r)
{
    ++m_state.evaluations;
    const bool failed = r.failed || !std::isfinite(r.fitness);
    if (failed) {
        ++m_state.failed;
        if (m_firstFailure.empty())
            m_firstFailure = r.endReason + (r.message.empty() ? "" : ": " + r.message);
        return;
    }
    if (r.fitness > m_state.bestScore) {
        m_state.bestScore = r.fitness;
        m_state.bestGenome = genome;
    }
}

bool OptimiseRun::scoreMany(const std::vector<std::vector<double>> &genomes,
                            std::vector<double> &scores)
{
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<EvaluationResult> results(genomes.size());
    BatchWork work;
    work.evaluator = &*m_evaluator;
    work.genes = genomes;
    work.onResult = [&](const ResultMessage &m) { results[size_t(m.index)] = m.result; };
    work.stop = &gOptimiseStop;
    std::string error;
    const BatchOutcome outcome =
        m_mpi ? runMpiCoordinator(*m_mpi, work, error, &m_rounds) : m_workers->run(work, error);
    m_evaluationSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (outcome == BatchOutcome::Failed)
        m_evaluationError = error;
    if (outcome != BatchOutcome::Finished)
        return false;
    // In the order asked, whatever order they finished in: the best does not depend on --jobs.
    scores.clear();
    for (size_t i = 0; i < genomes.size(); ++i) {
        record(genomes[i], results[i]);
        scores.push_back(results[i].failed ? std::nan("") : results[i].fitness);
    }
    return true;
}

bool OptimiseRun::prepare(std::string &error)
{
    const bool resuming = !m_options.resumeDir.empty();
    m_dir = absolutePath(resuming ? m_options.resumeDir : m_options.outputDir);
    const std::string checkpoint = inDir(m_dir, kCheckpointFile);
    CommandLineOptions &o = m_options.model;
    if (resuming) {
        if (!readCheckpoint(checkpoint, m_state, error))
            return false;
        // What was not given is the run's own; what was given must be the run's.
        auto refuse = [&](const std::string &what, const std::string &was, const std::string &now) {
            error = m_dir + " was made with " + what + " " + was + ", not " + now +
                    ": resume it with the same inputs, or start a new run in another "
                    "--output-dir";
            return false;
        };
        if (o.configFile.empty())
            o.configFile = m_state.templatePath;
        if (m_options.genome.empty())
            m_options.genome = m_state.genomePath;
        if (m_options.algorithm.empty())
            m_options.algorithm = m_state.algorithm;
        if (m_options.algorithm != m_state.algorithm)
            return refuse("the algorithm", m_state.algorithm, m_options.algorithm);
        const std::string templateSha = fileSha256Hex(o.configFile);
        if (templateSha != m_state.templateSha)
            return refuse("the template",
                          m_state.templatePath + " (SHA-256 " + m_state.templateSha.substr(0, 12) +
                              "...)",
                          absolutePath(o.configFile) + " (SHA-256 " +
                              (templateSha.empty() ? std::string("unreadable")
                                                   : templateSha.substr(0, 12) + "...") +
                              ")");
        const std::string genomeSha = fileSha256Hex(m_options.genome);
        if (genomeSha != m_state.genomeSha)
            return refuse("the start genome", m_state.genomePath,
                          absolutePath(m_options.genome) + " (its contents differ)");
        if (m_options.seedGiven && m_options.seed != m_state.seed)
            return refuse("--seed", std::to_string(m_state.seed), std::to_string(m_options.seed));
        if (m_options.populationSizeGiven && m_options.populationSize != m_state.populationSize)
            return refuse("--population-size", std::to_string(m_state.populationSize),
                          std::to_string(m_options.populationSize));
        if (!m_options.algorithmOptions.empty() &&
            optionsText(m_options.algorithmOptions) != m_state.options)
            return refuse("the algorithm options", m_state.options,
                          optionsText(m_options.algorithmOptions));
        if (o.corrections && correctionsText(o) != m_state.corrections)
            return refuse("--corrections", m_state.corrections, correctionsText(o));
        m_options.seed = m_state.seed;
        m_options.populationSize = m_state.populationSize;
        // The options as the run was started with them.
        m_options.algorithmOptions.clear();
        if (m_state.options != "none")
            for (const QString &kv :
                 QString::fromStdString(m_state.options).split(' ', Qt::SkipEmptyParts)) {
                const qsizetype equals = kv.indexOf('=');
                m_options.algorithmOptions.emplace_back(kv.left(equals).toStdString(),
                                                        kv.mid(equals + 1).toStdString());
            }
        if (m_state.corrections != "model" && !o.corrections) {
            CommandLineResult c = parseCommandLine({"--corrections", m_state.corrections});
            o.corrections = c.options.corrections;
        }
    } else {
        const QDir dir(QString::fromStdString(m_dir));
        if (dir.exists(kCheckpointFile) || dir.exists(kConvergenceFile)) {
            error = m_dir + " holds a run already: --resume " + m_dir +
                    " continues it; give another --output-dir for a new one";
            return false;
        }
        if (!QDir().mkpath(QString::fromStdString(m_dir))) {
            error = "cannot make the output folder " + m_dir;
            return false;
        }
    }

    DiagnosticList inputs;
    m_template = GenomeTemplate::readFile(o.configFile, o.limits, inputs);
    m_genome = readGenomeFile(m_options.genome, inputs);
    std::cerr << inputs.formatAll();
    if (inputs.hasErrors() || !m_template->usable() || !m_genome) {
        error = std::to_string(inputs.errorCount()) +
                " error(s) in the genome template or the start genome; nothing was run";
        return false;
    }
    const Genome &g = *m_genome;
    if (g.values.empty()) {
        error = m_options.genome + " has no genes: expected at least one to optimise";
        return false;
    }
    if (m_template->constantGenesNeeded() > int(g.values.size())) {
        error = o.configFile + " uses g(" + std::to_string(m_template->constantGenesNeeded() - 1) +
                ") but " + m_options.genome + " has " + std::to_string(g.values.size()) +
                " genes: expected at least " + std::to_string(m_template->constantGenesNeeded());
        return false;
    }
    for (size_t i = 0; i < g.values.size(); ++i)
        if (!(g.lowBounds[i] <= g.highBounds[i]) || !std::isfinite(g.lowBounds[i]) ||
            !std::isfinite(g.highBounds[i])) {
            error = m_options.genome + ": gene g(" + std::to_string(i) + ") has the bounds " +
                    g17(g.lowBounds[i]) + " to " + g17(g.highBounds[i]) +
                    ": expected finite bounds with the low one not above the high one";
            return false;
        }

    EvaluatorSettings settings;
    settings.parseOptions = parseOptionsOf(o);
    settings.allowModelPaths = o.allowModelPaths;
    m_evaluator.emplace(*m_template, settings);
    if (!m_mpi)
        m_workers.emplace(*m_evaluator, m_options.jobs);

    // The template's diagnostics, once, from the start genome's build.
    std::string suppressed;
    const DiagnosticList first = m_evaluator->firstBuildDiagnostics(g.values, &suppressed);
    std::cerr << first.formatAll();
    if (first.hasErrors()) {
        error = "the template filled in with the start genome cannot be built; nothing was run";
        return false;
    }
    if (!suppressed.empty())
        std::cerr << "gaitsym optimise: the template asks to write " << suppressed
                  << "; an optimisation writes no model state, kinematics, dump or score files\n";

    std::string moduleError;
    void *symbol = loadModuleSymbol(kOptimiseModuleFile, kOptimiseApiSymbol, moduleError);
    if (!symbol) {
        error = "the optimiser cannot be loaded: " + moduleError;
        return false;
    }
    const auto *api = reinterpret_cast<const GaitsymOptimiseApi *(*)()>(symbol)();
    if (!api || api->version != kGaitsymOptimiseApiVersion) {
        error = "the module " + runtimeModulePath(kOptimiseModuleFile) +
                " is of another version of gaitsym";
        return false;
    }
    OptimiserSettings os;
    os.algorithm = m_options.algorithm;
    os.options = m_options.algorithmOptions;
    os.start = g.values;
    os.lowBounds = g.lowBounds;
    os.highBounds = g.highBounds;
    os.standardDeviations = g.standardDeviations;
    os.seed = m_options.seed;
    os.populationSize = m_options.populationSize;
    m_optimiser = api->create(os, error);
    if (!m_optimiser)
        return false;

    if (resuming) {
        if (!m_optimiser->restore(m_state.pagmoState, error))
            return false;
        // The log keeps the rows up to the checkpoint's generation.
        const std::string kept = convergenceUpTo(inDir(m_dir, kConvergenceFile), m_state);
        if (!writeAtomically(inDir(m_dir, kConvergenceFile), kept, error))
            return false;
    } else {
        m_state.templatePath = absolutePath(o.configFile);
        m_state.templateSha = fileSha256Hex(o.configFile);
        m_state.genomePath = absolutePath(m_options.genome);
        m_state.genomeSha = fileSha256Hex(m_options.genome);
        m_state.algorithm = m_options.algorithm;
        m_state.options = optionsText(m_options.algorithmOptions);
        m_state.corrections = correctionsText(o);
        m_state.seed = m_options.seed;
        m_state.populationSize = m_options.populationSize;
        m_state.bestGenome = g.values;
    }
    return true;
}

// After a generation: its best genome and model, the log's row, the checkpoint.
bool OptimiseRun::finishGeneration(std::string &error)
{
    char name[32];
    std::snprintf(name, sizeof name, "generation-%04d", m_state.generation);
    const std::string genomeText = genomeFileText(*m_genome, m_state.bestGenome);
    DiagnosticList problems;
    const auto substitution = m_template->substitute(m_state.bestGenome, problems);
    const std::string modelText = substitution ? substitution->text : std::string();
    if (!writeAtomically(inDir(m_dir, std::string(name) + ".txt"), genomeText, error) ||
        !writeAtomically(inDir(m_dir, std::string(name) + ".xml"), modelText, error) ||
        !writeAtomically(inDir(m_dir, "best.txt"), genomeText, error) ||
        !writeAtomically(inDir(m_dir, "best.xml"), modelText, error))
        return false;

    const std::vector<double> scores = m_optimiser->populationScores();
    double worst = scores.empty() ? kFailedScore : scores.front();
    for (double s : scores)
        worst = std::min(worst, s);
    char row[256];
    std::snprintf(row, sizeof row, "%d\t%lld\t%.17g\t%.17g\t%.17g\t%.3f\n", m_state.generation,
                  m_state.evaluations, m_state.bestScore, meanOf(scores), worst, m_state.elapsed);
    // The log is made with the initial population's row, so that a run stopped before it
    // leaves nothing that looks like a run to resume.
    if (m_state.generation == 0 &&
        !writeAtomically(inDir(m_dir, kConvergenceFile), convergenceHead(m_state), error))
        return false;
    QFile log(QString::fromStdString(inDir(m_dir, kConvergenceFile)));
    if (!log.open(QIODevice::WriteOnly | QIODevice::Append) || log.write(row) < 0 || !log.flush()) {
        error =
            "cannot write " + log.fileName().toStdString() + ": " + log.errorString().toStdString();
        return false;
    }
    log.close();

    std::string pagmoState;
    if (!m_optimiser->save(pagmoState, error))
        return false;
    m_state.pagmoState = std::move(pagmoState);
    return writeAtomically(inDir(m_dir, kCheckpointFile), checkpointBytes(m_state), error);
}

int OptimiseRun::run()
{
    const int status = generations();
    // The other ranks finish with rank 0 (a stopped run ends them all instead, in the caller).
    if (m_mpi && status < 128)
        finishMpiRounds(*m_mpi, m_rounds);
    return status;
}

int OptimiseRun::generations()
{
    std::string error;
    if (!prepare(error)) {
        std::cerr << "gaitsym optimise: error: " << error << "\n";
        return 1;
    }
    std::signal(SIGINT, onOptimiseSignal);
    std::signal(SIGTERM, onOptimiseSignal);
    OptimiserCallbacks callbacks;
    callbacks.scoreMany = [this](const std::vector<std::vector<double>> &genomes,
                                 std::vector<double> &scores) {
        return scoreMany(genomes, scores);
    };
    callbacks.scoreOne = [this](const std::vector<double> &genome) { return scoreOne(genome); };

    Progress progress;
    progress.evaluationsAtStart = m_state.evaluations;
    progress.generationAtStart = m_state.generation;
    m_stateAtResume = m_state.elapsed;
    const std::string resumeHint = "gaitsym optimise --resume " + m_dir;
    if (m_state.generation >= m_options.generations) {
        std::cerr << "gaitsym optimise: " << m_dir << " is at generation " << m_state.generation
                  << " already (--generations " << m_options.generations
                  << "); give more --generations to go on\n";
        return 0;
    }
    if (m_state.generation >= 0)
        std::cerr << "gaitsym optimise: resuming " << m_dir << " after generation "
                  << m_state.generation << "\n";

    while (m_state.generation < m_options.generations) {
        if (gOptimiseStop)
            break;
        const bool initial = m_state.generation < 0;
        const GenerationOutcome outcome = initial ? m_optimiser->initialise(callbacks, error)
                                                  : m_optimiser->evolve(callbacks, error);
        if (outcome == GenerationOutcome::Failed) {
            std::cerr << "gaitsym optimise: error: " << error << "\n";
            return 1;
        }
        if (outcome == GenerationOutcome::Stopped) {
            if (!m_evaluationError.empty()) {
                std::cerr << "gaitsym optimise: error: " << m_evaluationError << "\n";
                return 1;
            }
            break;
        }
        ++m_state.generation;
        m_state.elapsed = m_stateAtResume + progress.seconds();
        if (!finishGeneration(error)) {
            std::cerr << "gaitsym optimise: error: " << error << "\n";
            return 1;
        }
        // The generation's line.
        const double seconds = progress.seconds();
        const long long evaluated = m_state.evaluations - progress.evaluationsAtStart;
        const int generationsDone = m_state.generation - progress.generationAtStart;
        const std::vector<double> scores = m_optimiser->populationScores();
        char line[400];
        int n = std::snprintf(line, sizeof line,
                              "gaitsym optimise: generation %d of %d: best %.10g, mean %.6g, "
                              "%.3g evaluations/s",
                              m_state.generation, m_options.generations, m_state.bestScore,
                              meanOf(scores), seconds > 0 ? evaluated / seconds : 0.0);
        if (generationsDone > 0 && m_state.generation < m_options.generations)
            n += std::snprintf(line + n, sizeof line - size_t(n), ", %s left",
                               secondsText(seconds / generationsDone *
                                           (m_options.generations - m_state.generation))
                                   .c_str());
        if (m_state.failed > 0)
            n += std::snprintf(line + n, sizeof line - size_t(n), ", %lld failed", m_state.failed);
        if (m_state.misses > 0)
            std::snprintf(line + n, sizeof line - size_t(n), ", %lld scored in-process",
                          m_state.misses);
        std::cerr << line << "\n";
    }

    const double seconds = progress.seconds();
    const int generationsDone = m_state.generation - progress.generationAtStart;
    const double overhead = seconds - m_evaluationSeconds;
    if (gOptimiseStop && m_state.generation < 0) {
        std::cerr << "gaitsym optimise: stopped before the initial population was scored; "
                     "nothing was written: run the same command again to start\n";
        return 128 + int(gOptimiseStop);
    }
    if (gOptimiseStop) {
        std::cerr << "gaitsym optimise: stopped after generation " << m_state.generation << "; "
                  << m_dir << " holds everything up to it; continue with: " << resumeHint << "\n";
        return 128 + int(gOptimiseStop);
    }
    char summary[600];
    std::snprintf(summary, sizeof summary,
                  "gaitsym optimise: %d generation%s, %lld evaluations (%lld now, in %s); best "
                  "%.17g in %s; %lld failed, %lld scored in-process (not predicted by the "
                  "recording pass); the optimiser's own work %.3g ms a generation, %.3g%% of "
                  "the time\n",
                  m_state.generation, m_state.generation == 1 ? "" : "s", m_state.evaluations,
                  m_state.evaluations - progress.evaluationsAtStart, secondsText(seconds).c_str(),
                  m_state.bestScore, inDir(m_dir, "best.txt").c_str(), m_state.failed,
                  m_state.misses, generationsDone > 0 ? 1000 * overhead / generationsDone : 0.0,
                  seconds > 0 ? 100 * overhead / seconds : 0.0);
    std::cerr << summary;
    if (!m_firstFailure.empty())
        std::cerr << "gaitsym optimise: the first failed evaluation: " << m_firstFailure << "\n";
    return 0;
}

} // namespace

std::string optimiseHelpText()
{
    return R"(Usage: gaitsym optimise -c TEMPLATE.xml --genome START.txt --algorithm NAME
                        --output-dir DIR [options]
       gaitsym optimise --resume DIR [--generations N] [--jobs N]
       mpirun -np K gaitsym optimise ...   (genomes scored over the MPI ranks)
Searches the genes of a genome template for the highest score with one of pagmo2's algorithms
(docs/optimise.md). The start genome's values are the first individual and its low and high
bounds bound the search. Each genome is scored as `gaitsym -m TEMPLATE -c GENOME` would score
it, over worker processes (or MPI ranks), writing no dumps, score files or model-named
outputs. The score is maximised (pagmo2 minimises, so it is given the score's negative).

Options:
  -c, --config FILE         the genome template ([[expressions]] of g(i) filled in)
  --genome FILE             the start genome (GaitSym's genome format)
  --algorithm NAME          cmaes (CMA-ES), de (differential evolution), sga (simple genetic
                            algorithm) or pso (particle swarm, pagmo2's pso_gen)
  --algorithm-option KEY=VALUE
                            one of pagmo2's parameters of the algorithm (repeatable):
                            cmaes: cc cs c1 cmu sigma0 ftol xtol
                            de: F CR variant ftol xtol
                            sga: cr eta_c m param_m param_s crossover mutation selection
                            pso: omega eta1 eta2 max_vel variant neighb_type neighb_param
                            (the others keep pagmo2's defaults; cmaes's sigma0 defaults to the
                            genome's standard deviations over its bound widths)
  --output-dir DIR          the run's folder: convergence.tsv, generation-NNNN.txt and .xml,
                            best.txt, best.xml, checkpoint.bin
  --resume DIR              continue the run in DIR from its checkpoint (the other inputs are
                            the run's own; any given must be the same)
  --population-size N       individuals a generation (default 32)
  --generations N           generations after the initial population (default 100)
  -j, --jobs N              worker processes (default: the number of cores); under mpirun
                            each rank scores one genome at a time and --jobs is not used
  --seed N                  the seed of the algorithm and the initial population (default 1)
  --corrections LIST        corrections of GaitSym 2014's computations (as gaitsym --help)
  --allow-model-paths       accept a template that names files outside the working folder
  -g, --graphicsRoot DIR    folder searched first for the mesh files of Density bodies
  -N, --NewStylePositionInputs  start reading with OldStyleInputs="false"
  --max-file-size BYTES, --max-elements N, --max-numbers N, --max-name-length BYTES,
  --max-id-length BYTES, --max-value-length BYTES, --max-mesh-size BYTES,
  --max-mesh-vertices N, --max-mesh-triangles N
                            the input limits, as gaitsym --help describes them
  -h, --help                this help

A failed evaluation (the model cannot be built, the simulation fails numerically, its worker
dies) scores the worst finite value, -1.7976931348623157e308. SIGINT or SIGTERM stop the run
after its last finished generation; --resume DIR continues it, and reaches the same genomes
bit for bit as a run that was not stopped.
)";
}

int runOptimiseCommand(const std::vector<std::string> &arguments)
{
    OptimiseOptions options;
    std::string message;
    switch (parseOptimiseOptions(arguments, options, message)) {
    case Parsed::Help:
        std::cout << optimiseHelpText();
        return 0;
    case Parsed::Error:
        std::cerr << "gaitsym optimise: error: " << message << "\n";
        return 1;
    case Parsed::Run:
        break;
    }
    if (!launchedByMpi()) {
        OptimiseRun run(options, nullptr);
        return run.run();
    }

    std::string error;
    const std::optional<MpiSession> mpi = startMpi(error);
    if (!mpi) {
        std::cerr << "gaitsym optimise: error: started by an MPI launcher, but MPI cannot be "
                     "used: "
                  << error << "\n";
        return 1;
    }
    int status = 0;
    if (mpi->rank == 0) {
        if (options.jobsGiven)
            std::cerr << "gaitsym optimise: --jobs is not used under mpirun (each of the "
                      << mpi->size << " ranks scores one genome at a time)\n";
        OptimiseRun run(options, &*mpi);
        status = run.run();
        if (status >= 128)
            mpi->api->abort(status); // stopped: the genomes other ranks are scoring are dropped
    } else {
        // The other ranks print nothing: rank 0 reports the inputs' problems once. A resumed
        // run's template and corrections are in its checkpoint.
        CommandLineOptions model = options.model;
        RunState state;
        std::string ignored;
        if (!options.resumeDir.empty() &&
            readCheckpoint(inDir(absolutePath(options.resumeDir), kCheckpointFile), state,
                           ignored)) {
            if (model.configFile.empty())
                model.configFile = state.templatePath;
            if (!model.corrections && state.corrections != "model")
                model.corrections =
                    parseCommandLine({"--corrections", state.corrections}).options.corrections;
        }
        DiagnosticList diagnostics;
        const GenomeTemplate genomeTemplate =
            GenomeTemplate::readFile(model.configFile, model.limits, diagnostics);
        EvaluatorSettings settings;
        settings.parseOptions = parseOptionsOf(model);
        settings.allowModelPaths = model.allowModelPaths;
        const Evaluator evaluator(genomeTemplate, settings);
        status = runMpiWorker(*mpi, evaluator);
    }
    mpi->api->finalise();
    return status;
}

} // namespace gaitsym
