// SPDX-License-Identifier: GPL-3.0-or-later
// BatchCommand: the options of `gaitsym batch`, the results file, progress and the choice of
// engine (worker processes, or MPI ranks when started by mpirun).
#include "BatchCommand.h"

#include "CommandLine.h"

#include "batch/BatchWork.h"
#include "batch/GenomeFile.h"
#include "batch/GenomeTemplate.h"
#include "batch/MpiBatch.h"
#include "batch/ResultsFile.h"

#include <QFile>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <set>
#include <thread>

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

namespace gaitsym {

namespace {

// The options of the plain command that batch and optimise take as they are, and whether each
// has a value.
const std::set<std::string> kForwardedWithValue = {
    "-c", "--config", "--corrections", "-g", "--graphicsRoot", "--max-file-size",
    "--max-elements", "--max-numbers", "--max-name-length", "--max-id-length",
    "--max-value-length", "--max-mesh-size", "--max-mesh-vertices", "--max-mesh-triangles"};
const std::set<std::string> kForwardedFlags = {"--allow-model-paths", "-N",
                                               "--NewStylePositionInputs"};

} // namespace

// The cores this process may run on (a cluster job's allocation, taskset).
int availableCores()
{
    cpu_set_t cpus;
    CPU_ZERO(&cpus);
    const int n = sched_getaffinity(0, sizeof cpus, &cpus) == 0
                      ? CPU_COUNT(&cpus)
                      : int(std::thread::hardware_concurrency());
    return std::max(1, n);
}

std::string secondsText(double s)
{
    char text[32];
    if (s >= 3600)
        std::snprintf(text, sizeof text, "%dh%02dm", int(s / 3600), int(std::fmod(s, 3600) / 60));
    else if (s >= 60)
        std::snprintf(text, sizeof text, "%dm%02ds", int(s / 60), int(std::fmod(s, 60)));
    else
        std::snprintf(text, sizeof text, "%.0fs", s);
    return text;
}

std::string correctionsText(const CommandLineOptions &o)
{
    if (!o.corrections)
        return "model";
    std::string text;
    for (const auto &name : o.corrections->names())
        text += (text.empty() ? "" : ",") + name;
    return text.empty() ? "none" : text;
}

ParseOptions parseOptionsOf(const CommandLineOptions &o)
{
    ParseOptions p;
    p.limits = o.limits;
    p.meshLimits = o.meshLimits;
    p.newStyleInputs = o.newStyleInputs;
    p.graphicsRoot = o.graphicsRoot;
    p.sanityTolerance = o.sanityTolerance;
    p.corrections = o.corrections;
    return p;
}

bool isForwardedOption(const std::string &option, bool *takesValue)
{
    *takesValue = kForwardedWithValue.count(option) > 0;
    return *takesValue || kForwardedFlags.count(option) > 0;
}

namespace {

volatile std::sig_atomic_t gBatchStop = 0;
extern "C" void onBatchSignal(int signal)
{
    gBatchStop = signal;
}

struct BatchOptions {
    CommandLineOptions model; // -c, --corrections, --allow-model-paths, limits, -g, -N
    std::string population;
    std::string out;
    int jobs = 0; // 0: the number of cores
    bool jobsGiven = false;
};

enum class Parsed { Run, Help, Error };

Parsed parseBatchOptions(const std::vector<std::string> &args, BatchOptions &options,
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
        if (a == "-h" || a == "--help")
            return Parsed::Help;
        if (a == "--population") {
            if (!value(options.population)) {
                message = "--population needs a population file (one genome per line)";
                return Parsed::Error;
            }
        } else if (a == "--out") {
            if (!value(options.out)) {
                message = "--out needs the results file to write (or to continue)";
                return Parsed::Error;
            }
        } else if (a == "--jobs" || a == "-j") {
            std::string text;
            char *end = nullptr;
            long n = 0;
            if (value(text))
                n = std::strtol(text.c_str(), &end, 10);
            if (!end || *end || n < 1 || n > 4096) {
                message = a + " needs a number of worker processes (1 to 4096)";
                return Parsed::Error;
            }
            options.jobs = int(n);
            options.jobsGiven = true;
        } else if (kForwardedWithValue.count(a)) {
            forwarded.push_back(a);
            if (i + 1 < args.size())
                forwarded.push_back(args[++i]);
        } else if (kForwardedFlags.count(a)) {
            forwarded.push_back(a);
        } else if (!a.empty() && a[0] == '-') {
            message = "gaitsym batch has no option " + a + " (gaitsym batch --help lists them)";
            return Parsed::Error;
        } else {
            forwarded.push_back("-c");
            forwarded.push_back(a);
        }
    }
    CommandLineResult plain = parseCommandLine(forwarded);
    if (plain.action == CommandLineResult::Error) {
        message = plain.message;
        return Parsed::Error;
    }
    options.model = plain.options;
    if (options.model.configFile.empty()) {
        message = "gaitsym batch needs a genome template (-c TEMPLATE.xml)";
        return Parsed::Error;
    }
    if (options.population.empty()) {
        message = "gaitsym batch needs a population file (--population FILE)";
        return Parsed::Error;
    }
    if (options.out.empty()) {
        message = "gaitsym batch needs a results file (--out FILE.tsv)";
        return Parsed::Error;
    }
    if (options.jobs == 0)
        options.jobs = availableCores();
    return Parsed::Run;
}

// The batch's progress: on a terminal one line rewritten in place, otherwise a plain line
// every 10 seconds.
class BatchProgress {
public:
    BatchProgress(int total, int alreadyDone, bool terminal)
        : m_total(total), m_done(alreadyDone), m_firstDone(alreadyDone), m_terminal(terminal)
    {
    }
    void record(int row, const EvaluationResult &r)
    {
        ++m_done;
        if (r.failed)
            ++m_failed;
        if (!r.failed && std::isfinite(r.fitness) && (m_bestRow == 0 || r.fitness > m_best)) {
            m_best = r.fitness;
            m_bestRow = row;
        }
        if (r.failed && m_firstFailure.empty())
            m_firstFailure = "row " + std::to_string(row) + ": " + r.endReason +
                             (r.message.empty() ? "" : ": " + r.message);
        show(false);
    }
    void show(bool force)
    {
        const auto now = std::chrono::steady_clock::now();
        const double since = std::chrono::duration<double>(now - m_last).count();
        if (!force && since < (m_terminal ? 0.2 : 10.0))
            return;
        m_last = now;
        const double elapsed = std::chrono::duration<double>(now - m_start).count();
        const int evaluated = m_done - m_firstDone;
        const double rate = elapsed > 0 ? evaluated / elapsed : 0;
        char line[320];
        int n = std::snprintf(line, sizeof line, "gaitsym batch: %d of %d rows, %.3g evaluations/s",
                              m_done, m_total, rate);
        if (rate > 0 && m_done < m_total)
            n += std::snprintf(line + n, sizeof line - size_t(n), ", %s left",
                               secondsText((m_total - m_done) / rate).c_str());
        if (m_bestRow > 0)
            n += std::snprintf(line + n, sizeof line - size_t(n), ", best %.10g (row %d)", m_best,
                               m_bestRow);
        if (m_failed > 0)
            std::snprintf(line + n, sizeof line - size_t(n), ", %d failed", m_failed);
        if (m_terminal) {
            std::fprintf(stderr, "\r\033[K%s", line);
            m_shown = true;
        } else {
            std::fprintf(stderr, "%s\n", line);
        }
    }
    void erase()
    {
        if (m_shown)
            std::fputs("\r\033[K", stderr);
        m_shown = false;
    }
    int failed() const { return m_failed; }
    int evaluated() const { return m_done - m_firstDone; }
    const std::string &firstFailure() const { return m_firstFailure; }
    double elapsed() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    }

private:
    int m_total, m_done, m_firstDone;
    bool m_terminal;
    bool m_shown = false;
    int m_failed = 0;
    double m_best = 0;
    int m_bestRow = 0;
    std::string m_firstFailure;
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point m_last = m_start;
};

bool writeText(int fd, const std::string &text)
{
    size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        done += size_t(n);
    }
    return true;
}

// The batch on this process (and, under MPI, rank 0): everything but the evaluation itself.
int coordinate(const BatchOptions &options, const std::optional<MpiSession> &mpi)
{
    auto release = [&] {
        if (mpi)
            releaseMpiWorkers(*mpi);
    };
    const CommandLineOptions &o = options.model;
    DiagnosticList inputs;
    const GenomeTemplate genomeTemplate = GenomeTemplate::readFile(o.configFile, o.limits, inputs);
    auto population = readPopulationFile(options.population, inputs);
    std::cerr << inputs.formatAll();
    if (inputs.hasErrors() || !genomeTemplate.usable() || !population) {
        std::cerr << "gaitsym batch: " << inputs.errorCount()
                  << " error(s) in the genome template or the population; nothing was run\n";
        release();
        return 1;
    }
    const std::vector<PopulationRow> &rows = *population;
    if (rows.empty()) {
        std::cerr << "gaitsym batch: " << options.population
                  << " holds no genome (one genome per line: genes separated by tabs, commas or "
                     "spaces)\n";
        release();
        return 1;
    }

    const std::string comment =
        resultsComment(fileSha256Hex(o.configFile), fileSha256Hex(options.population),
                       correctionsText(o));
    ExistingResults existing;
    std::string error;
    if (!readExistingResults(options.out, comment, int(rows.size()), existing, error)) {
        std::cerr << "gaitsym batch: error: " << error << "\n";
        release();
        return 1;
    }

    // The evaluator is made before anything is simulated: it keeps the random seed a fresh
    // process starts with.
    EvaluatorSettings settings;
    settings.parseOptions = parseOptionsOf(o);
    settings.allowModelPaths = o.allowModelPaths;
    const Evaluator evaluator(genomeTemplate, settings);

    // The rows still to do; a row whose gene count differs from row 1's fails at once.
    const size_t genesExpected = rows.front().genes.size();
    std::vector<const PopulationRow *> pending;
    std::vector<std::pair<int, EvaluationResult>> immediate;
    for (const PopulationRow &row : rows) {
        if (existing.rows.count(row.row))
            continue;
        if (row.genes.size() != genesExpected) {
            EvaluationResult r;
            r.fitness = std::nan("");
            r.failed = true;
            r.endReason = "gene_count";
            r.message = options.population + ":" + std::to_string(row.line) + ": this row has " +
                        std::to_string(row.genes.size()) + " genes where row 1 has " +
                        std::to_string(genesExpected);
            immediate.emplace_back(row.row, r);
            continue;
        }
        pending.push_back(&row);
    }
    if (!existing.rows.empty())
        std::cerr << "gaitsym batch: continuing " << options.out << ": "
                  << existing.rows.size() << " of " << rows.size() << " rows are done\n";

    // The template's diagnostics, once, from its first build.
    if (!pending.empty()) {
        std::string suppressed;
        const DiagnosticList first = evaluator.firstBuildDiagnostics(pending.front()->genes,
                                                                     &suppressed);
        DiagnosticList shown;
        for (const auto &d : first.items())
            if (d.severity != Severity::Error)
                shown.add(d);
        std::cerr << shown.formatAll();
        if (first.hasErrors())
            std::cerr << "gaitsym batch: row " << pending.front()->row
                      << " cannot be built (its message in the results says why); the other "
                         "rows are tried\n";
        if (!suppressed.empty())
            std::cerr << "gaitsym batch: the template asks to write " << suppressed
                      << "; a batch writes no model state, kinematics, dump or score files\n";
    }

    // The results file: made with its comment and header, or continued after its last
    // complete line.
    const QString outName = QString::fromStdString(options.out);
    if (!existing.exists || existing.completeBytes == 0) {
        QFile file(outName);
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
            file.write(QByteArray::fromStdString(comment + "\n" + kResultsHeader + "\n")) < 0) {
            std::cerr << "gaitsym batch: error: cannot write " << options.out << ": "
                      << file.errorString().toStdString() << "\n";
            release();
            return 1;
        }
    } else if (!QFile::resize(outName, existing.completeBytes)) {
        std::cerr << "gaitsym batch: error: cannot continue " << options.out
                  << " (it cannot be truncated to its last complete line)\n";
        release();
        return 1;
    }
    const int fd = ::open(options.out.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd < 0) {
        std::cerr << "gaitsym batch: error: cannot write " << options.out << ": "
                  << std::strerror(errno) << "\n";
        release();
        return 1;
    }

    BatchProgress progress(int(rows.size()), int(existing.rows.size()), isatty(2) != 0);
    bool writeFailed = false;
    auto record = [&](int row, const EvaluationResult &r) {
        if (!writeText(fd, resultLine(row, r)))
            writeFailed = true;
        progress.record(row, r);
    };
    for (const auto &[row, r] : immediate)
        record(row, r);

    BatchWork work;
    work.evaluator = &evaluator;
    for (const PopulationRow *row : pending)
        work.genes.push_back(row->genes);
    work.onResult = [&](const ResultMessage &m) {
        record(pending[size_t(m.index)]->row, m.result);
    };
    work.tick = [&] { progress.show(false); };
    work.stop = &gBatchStop;
    std::signal(SIGINT, onBatchSignal);
    std::signal(SIGTERM, onBatchSignal);

    const BatchOutcome outcome =
        mpi ? runMpiCoordinator(*mpi, work, error) : runWorkerPool(work, options.jobs, error);
    progress.erase();
    ::close(fd);
    if (writeFailed)
        std::cerr << "gaitsym batch: error: writing " << options.out
                  << " failed (is the disk full?); run again to continue\n";
    if (outcome == BatchOutcome::Failed) {
        std::cerr << "gaitsym batch: error: " << error << "\n";
        return 1;
    }
    if (outcome == BatchOutcome::Stopped) {
        std::cerr << "gaitsym batch: stopped; the finished rows are in " << options.out
                  << "; the same command continues the batch\n";
        return 128 + int(gBatchStop);
    }
    if (!sortResultsFile(options.out, error)) {
        std::cerr << "gaitsym batch: error: " << error << "\n";
        return 1;
    }
    std::cerr << "gaitsym batch: " << rows.size() << " rows in " << options.out << " ("
              << progress.evaluated() << " evaluated now in " << secondsText(progress.elapsed())
              << ", " << progress.failed() << " failed)\n";
    if (!progress.firstFailure().empty())
        std::cerr << "gaitsym batch: the first failure: " << progress.firstFailure() << "\n";
    return writeFailed ? 1 : 0;
}

} // namespace

std::string batchHelpText()
{
    return R"(Usage: gaitsym batch -c TEMPLATE.xml --population P.tsv --out RESULTS.tsv [options]
       mpirun -np K gaitsym batch -c TEMPLATE.xml --population P.tsv --out RESULTS.tsv
Evaluates every genome of a population with a genome template (docs/batch.md): each row is
substituted into the template, read, built and run as `gaitsym -m TEMPLATE -c GENOME` would run
it, and its score goes into the results file. No dumps, score files, model states or kinematics
are written, whatever the template asks. Run again with the same --out, the rows already there
are skipped; a results file made from another template or population is refused.

Options:
  -c, --config FILE         the genome template ([[expressions]] filled in from each genome)
  --population FILE         one genome per line: genes separated by tabs, commas or spaces;
                            '#' comments and blank lines are allowed
  --out FILE                the results (TSV): a '#' line with the inputs' SHA-256, the header
                            row fitness end_reason sim_time steps mechanical_energy
                            metabolic_energy message, then one line per row
  -j, --jobs N              worker processes (default: the number of cores); under mpirun
                            each rank evaluates one row at a time and --jobs is not used
  --corrections LIST        corrections of GaitSym 2014's computations (as gaitsym --help)
  --allow-model-paths       accept a template that names files outside the working folder
                            (none of them is written by a batch)
  -g, --graphicsRoot DIR    folder searched first for the mesh files of Density bodies
  -N, --NewStylePositionInputs  start reading with OldStyleInputs="false"
  --max-file-size BYTES, --max-elements N, --max-numbers N, --max-name-length BYTES,
  --max-id-length BYTES, --max-value-length BYTES, --max-mesh-size BYTES,
  --max-mesh-vertices N, --max-mesh-triangles N
                            the input limits, as gaitsym --help describes them
  -h, --help                this help

A row that cannot be evaluated (its substitution, reading or building fails, it has another
number of genes than row 1, the simulation fails numerically, or its worker process dies) has
fitness nan, its end reason, and the reason in the message column. SIGINT or SIGTERM stop the
batch with every finished row kept; the same command continues it.
)";
}

int runBatchCommand(const std::vector<std::string> &arguments)
{
    BatchOptions options;
    std::string message;
    switch (parseBatchOptions(arguments, options, message)) {
    case Parsed::Help:
        std::cout << batchHelpText();
        return 0;
    case Parsed::Error:
        std::cerr << "gaitsym batch: error: " << message << "\n";
        return 1;
    case Parsed::Run:
        break;
    }
    if (!launchedByMpi())
        return coordinate(options, std::nullopt);

    std::string error;
    const std::optional<MpiSession> mpi = startMpi(error);
    if (!mpi) {
        std::cerr << "gaitsym batch: error: started by an MPI launcher, but MPI cannot be used: "
                  << error << "\n";
        return 1;
    }
    int status = 0;
    if (mpi->rank == 0) {
        if (options.jobsGiven)
            std::cerr << "gaitsym batch: --jobs is not used under mpirun (each of the "
                      << mpi->size << " ranks evaluates one row at a time)\n";
        status = coordinate(options, mpi);
        if (status >= 128) {
            // Stopped: the rows other ranks are evaluating are dropped with them.
            mpi->api->abort(status);
        }
    } else {
        // The other ranks print nothing: rank 0 reports the template's problems once.
        DiagnosticList ignored;
        const GenomeTemplate genomeTemplate =
            GenomeTemplate::readFile(options.model.configFile, options.model.limits, ignored);
        EvaluatorSettings settings;
        settings.parseOptions = parseOptionsOf(options.model);
        settings.allowModelPaths = options.model.allowModelPaths;
        const Evaluator evaluator(genomeTemplate, settings);
        status = runMpiWorker(*mpi, evaluator);
    }
    mpi->api->finalise();
    return status;
}

} // namespace gaitsym
