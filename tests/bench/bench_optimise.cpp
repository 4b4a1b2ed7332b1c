// SPDX-License-Identifier: GPL-3.0-or-later
// bench_optimise: evaluations per second of `gaitsym optimise` with 1 and 2 worker processes,
// and the optimiser's own work per generation (pagmo2, the recording pass, the output files and
// the checkpoint: the generation's time not spent scoring) as a share of the generation's time,
// as the run's last line reports it. Two templates: the bundled hopper with a driver's timing and
// value as genes (3 s, 30000 steps an evaluation: a real model) and a launched ball (501 steps:
// the optimiser's work at its largest share). Alternating rounds, medians. Never fails on speed.
// Usage: bench_optimise --gaitsym BIN --example hopper.xml [--rounds N] [--csv FILE]
//                       [--label TEXT]
#include "BallModel.h"

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QSysInfo>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace {

using Clock = std::chrono::steady_clock;

QByteArray hopperTemplate(const std::string &examplePath)
{
    QFile f(QString::fromStdString(examplePath));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QByteArray text = f.readAll();
    const QByteArray pairs = "DurationValuePairs=\"0.1719 0.000 0.1968 0.703 0.3770 0.458\"";
    const qsizetype at = text.indexOf(pairs);
    if (at < 0)
        return {};
    text.replace(at, pairs.size(),
                 "DurationValuePairs=\"[[g(0)]] 0.000 0.1968 [[g(1)]] 0.3770 0.458\"");
    return text;
}

// Runs a command in a folder with stdout discarded and stderr captured; true on exit status 0.
bool run(const std::vector<std::string> &command, const std::string &folder, std::string &err)
{
    std::vector<std::string> args = command;
    std::vector<char *> argv;
    for (auto &a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string errFile = folder + "/stderr.txt";
    const pid_t pid = fork();
    if (pid == 0) {
        if (!std::freopen("/dev/null", "w", stdout) ||
            !std::freopen(errFile.c_str(), "w", stderr) || chdir(folder.c_str()) != 0)
            _exit(127);
        execvp(argv[0], argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    QFile f(QString::fromStdString(errFile));
    err = f.open(QIODevice::ReadOnly) ? f.readAll().toStdString() : std::string();
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

struct Case {
    std::string model, genome;
    int jobs, population, generations;
    std::vector<double> rates, overheadMs, overheadShare;
};

} // namespace

int main(int argc, char **argv)
{
    std::string gaitsym, example, csv, label;
    int rounds = 3;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i], v = argv[i + 1];
        if (a == "--gaitsym")
            gaitsym = v;
        else if (a == "--example")
            example = v;
        else if (a == "--rounds")
            rounds = std::max(1, std::stoi(v));
        else if (a == "--csv")
            csv = v;
        else if (a == "--label")
            label = v;
    }
    const QByteArray hopper = hopperTemplate(example);
    if (gaitsym.empty() || hopper.isEmpty()) {
        std::fprintf(stderr, "usage: bench_optimise --gaitsym BIN --example hopper.xml "
                             "[--rounds N] [--csv FILE] [--label TEXT]\n");
        return 2;
    }
    QTemporaryDir dir;
    const std::string folder = dir.path().toStdString();
    auto write = [&](const char *name, const QByteArray &bytes) {
        QFile f(dir.filePath(name));
        return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
    };
    if (!write("hopper.xml", hopper) || !write("ball.xml", gaitsym::test::ballTemplate()) ||
        !write("hopper.txt", "-1\n2\n0.1719 0.1 0.25 0.02\n0.703 0.3 1 0.05\n") ||
        !write("ball.txt", gaitsym::test::kBallStartGenome)) {
        std::fprintf(stderr, "bench_optimise: cannot write in %s\n", folder.c_str());
        return 1;
    }

    std::vector<Case> cases = {
        {"hopper", "hopper.txt", 1, 32, 2, {}, {}, {}},
        {"hopper", "hopper.txt", 2, 32, 2, {}, {}, {}},
        {"ball", "ball.txt", 1, 32, 60, {}, {}, {}},
        {"ball", "ball.txt", 2, 32, 60, {}, {}, {}},
    };
    static const QRegularExpression summary(
        "(\\d+) evaluations \\((\\d+) now.*own work ([0-9.e+-]+) ms a generation, ([0-9.e+-]+)% "
        "of the time");
    for (int round = 0; round < rounds; ++round) {
        for (Case &c : cases) {
            const std::string out = "run-" + c.model + "-" + std::to_string(c.jobs);
            QDir(dir.filePath(QString::fromStdString(out))).removeRecursively();
            const auto start = Clock::now();
            std::string err;
            const bool ok = run({gaitsym, "optimise", "-c", c.model + ".xml", "--genome", c.genome,
                                 "--algorithm", "de", "--output-dir", out, "--population-size",
                                 std::to_string(c.population), "--generations",
                                 std::to_string(c.generations), "--jobs", std::to_string(c.jobs)},
                                folder, err);
            const double s = std::chrono::duration<double>(Clock::now() - start).count();
            const auto m = summary.match(QString::fromStdString(err));
            if (!ok || !m.hasMatch()) {
                std::fprintf(stderr, "bench_optimise: %s with %d jobs failed:\n%s", c.model.c_str(),
                             c.jobs, err.c_str());
                return 1;
            }
            c.rates.push_back(m.captured(2).toDouble() / s);
            c.overheadMs.push_back(m.captured(3).toDouble());
            c.overheadShare.push_back(m.captured(4).toDouble() / 100);
        }
    }

    std::string text;
    char line[320];
    std::snprintf(
        line, sizeof line,
        "# %s; gaitsym optimise --algorithm de: the hopper (3 s, 30000 steps, population "
        "32 (the default), 2 generations) and a ball (501 steps, population 32, 60 generations), "
        "median of %d rounds; %s\n",
        label.c_str(), rounds, QSysInfo::prettyProductName().toUtf8().constData());
    text += line;
    text += "model,jobs,evaluations_per_second,ratio_to_one_job,own_work_ms_per_generation,"
            "own_work_share\n";
    for (size_t i = 0; i < cases.size(); ++i) {
        const Case &c = cases[i];
        const double one = median(cases[i - i % 2].rates);
        std::snprintf(line, sizeof line, "%s,%d,%.3f,%.2f,%.2f,%.4f\n", c.model.c_str(), c.jobs,
                      median(c.rates), median(c.rates) / one, median(c.overheadMs),
                      median(c.overheadShare));
        text += line;
    }
    std::fputs(text.c_str(), stdout);
    if (!csv.empty()) {
        QFile f(QString::fromStdString(csv));
        if (f.open(QIODevice::Append))
            f.write(text.data(), qint64(text.size()));
    }
    return 0;
}
