// SPDX-License-Identifier: GPL-3.0-or-later
// bench_batch: evaluations per second of `gaitsym batch` on the bundled example (the hopper, as a
// genome template with a driver's timing and value as genes) with 1 and 2 worker processes and
// with 1 and 2 MPI ranks, in alternating rounds so that the machine's noise falls on all alike;
// and, in this process, the share of one evaluation spent substituting, parsing and building
// (the rest is the simulation). Prints figures; never fails on speed.
// Usage: bench_batch --gaitsym BIN --example hopper.xml [--rows N] [--rounds N] [--mpirun BIN]
//                    [--csv FILE] [--label TEXT]
#include "batch/Evaluator.h"
#include "batch/GenomeTemplate.h"
#include "sim/Simulation.h"

#include <QDir>
#include <QFile>
#include <QSysInfo>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

using namespace gaitsym;

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since)
{
    return std::chrono::duration<double>(Clock::now() - since).count();
}

std::string hopperTemplate(const std::string &examplePath)
{
    QFile f(QString::fromStdString(examplePath));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    std::string text = f.readAll().toStdString();
    const std::string pairs = "DurationValuePairs=\"0.1719 0.000 0.1968 0.703 0.3770 0.458\"";
    const size_t at = text.find(pairs);
    if (at == std::string::npos)
        return {};
    text.replace(at, pairs.size(),
                 "DurationValuePairs=\"[[g(0)]] 0.000 0.1968 [[g(1)]] 0.3770 0.458\"");
    return text;
}

// Runs a command with stdout and stderr discarded; true when it exits with 0.
bool run(const std::vector<std::string> &command, const std::string &folder)
{
    std::vector<std::string> args = command;
    std::vector<char *> argv;
    for (auto &a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr) ||
            chdir(folder.c_str()) != 0)
            _exit(127);
        execvp(argv[0], argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

} // namespace

int main(int argc, char **argv)
{
    std::string gaitsym, example, mpirun = "mpirun", csv, label;
    int rows = 16, rounds = 3;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i], v = argv[i + 1];
        if (a == "--gaitsym")
            gaitsym = v;
        else if (a == "--example")
            example = v;
        else if (a == "--rows")
            rows = std::max(2, std::stoi(v));
        else if (a == "--rounds")
            rounds = std::max(1, std::stoi(v));
        else if (a == "--mpirun")
            mpirun = v;
        else if (a == "--csv")
            csv = v;
        else if (a == "--label")
            label = v;
    }
    if (gaitsym.empty() || example.empty()) {
        std::fprintf(stderr, "usage: bench_batch --gaitsym BIN --example hopper.xml [--rows N] "
                             "[--rounds N] [--mpirun BIN] [--csv FILE] [--label TEXT]\n");
        return 2;
    }
    const std::string text = hopperTemplate(example);
    if (text.empty()) {
        std::fprintf(stderr, "bench_batch: %s is not the bundled hopper\n", example.c_str());
        return 2;
    }
    QTemporaryDir dir;
    const std::string folder = dir.path().toStdString();
    {
        QFile t(dir.filePath("t.xml"));
        t.open(QIODevice::WriteOnly);
        t.write(text.data(), qint64(text.size()));
        QFile p(dir.filePath("p.tsv"));
        p.open(QIODevice::WriteOnly);
        for (int r = 0; r < rows; ++r)
            p.write(QByteArray::number(0.16 + 0.001 * r) + " " +
                    QByteArray::number(0.6 + 0.01 * r) + "\n");
    }

    // Where an evaluation's time goes, in this process: substitute + parse + build, then run.
    DiagnosticList diagnostics;
    const GenomeTemplate genomeTemplate =
        GenomeTemplate::fromText(text, dir.filePath("t.xml").toStdString(), diagnostics);
    const std::vector<double> genes = {0.1719, 0.703};
    double prepare = 0, whole = 0;
    const int samples = 5;
    for (int i = 0; i < samples; ++i) {
        auto start = Clock::now();
        DiagnosticList problems;
        auto substitution = genomeTemplate.substitute(genes, problems);
        ModelDescription model =
            parseModelText(substitution->text, genomeTemplate.fileName(), ParseOptions{});
        SimulationOptions options;
        options.writeNoFiles = true;
        {
            Simulation sim(model, options);
            prepare += seconds(start);
        }
        start = Clock::now();
        Evaluator evaluator(genomeTemplate, EvaluatorSettings{});
        evaluator.evaluate(genes);
        whole += seconds(start);
    }
    prepare /= samples;
    whole /= samples;

    struct Engine {
        std::string name;
        std::vector<std::string> command;
        std::vector<double> rates;
    };
    const std::vector<std::string> batch = {gaitsym, "batch", "-c", "t.xml", "--population",
                                            "p.tsv", "--out"};
    auto with = [&](std::vector<std::string> prefix, std::vector<std::string> extra) {
        std::vector<std::string> c = std::move(prefix);
        c.insert(c.end(), batch.begin(), batch.end());
        c.push_back("r.tsv");
        c.insert(c.end(), extra.begin(), extra.end());
        return c;
    };
    const std::vector<std::string> mpi = {mpirun, "--allow-run-as-root", "--oversubscribe",
                                          "-np"};
    std::vector<Engine> engines = {
        {"1 worker", with({}, {"--jobs", "1"}), {}},
        {"2 workers", with({}, {"--jobs", "2"}), {}},
        {"1 MPI rank", with({mpi[0], mpi[1], mpi[2], mpi[3], "1"}, {}), {}},
        {"2 MPI ranks", with({mpi[0], mpi[1], mpi[2], mpi[3], "2"}, {}), {}},
    };
    for (int round = 0; round < rounds; ++round) {
        for (Engine &e : engines) {
            QFile::remove(dir.filePath("r.tsv"));
            const auto start = Clock::now();
            const bool ok = run(e.command, folder);
            const double s = seconds(start);
            if (!ok) {
                std::fprintf(stderr, "bench_batch: %s failed\n", e.name.c_str());
                return 1;
            }
            e.rates.push_back(rows / s);
        }
    }

    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "# %s; %d rows of the bundled hopper (3 s, 30000 steps), "
                                     "median of %d rounds; %s\n",
                  label.c_str(), rows, rounds, QSysInfo::prettyProductName().toUtf8().constData());
    out += line;
    out += "engine,evaluations_per_second,ratio_to_one\n";
    for (size_t i = 0; i < engines.size(); ++i) {
        const double rate = median(engines[i].rates);
        const double one = median(engines[i < 2 ? 0 : 2].rates);
        std::snprintf(line, sizeof line, "%s,%.3f,%.2f\n", engines[i].name.c_str(), rate,
                      rate / one);
        out += line;
    }
    std::snprintf(line, sizeof line,
                  "share of an evaluation substituting parsing and building,%.5f,\n",
                  prepare / whole);
    out += line;
    std::snprintf(line, sizeof line, "one evaluation in this process (s),%.4f,\n", whole);
    out += line;
    std::fputs(out.c_str(), stdout);
    if (!csv.empty()) {
        QFile f(QString::fromStdString(csv));
        if (f.open(QIODevice::Append))
            f.write(out.data(), qint64(out.size()));
    }
    return 0;
}
