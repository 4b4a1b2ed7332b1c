// SPDX-License-Identifier: GPL-3.0-or-later
// bench_process: gaitsym as a whole process, as optimisation scripts run it: the wall time and
// peak resident memory of a 10-step pendulum run, and the chimpanzee's whole-process time less
// its own simulation time (start-up, parsing and building), each against a baseline binary in
// interleaved runs so that the machine's noise falls on both alike. Prints figures; never fails
// on speed. tools/bench-process.sh installs the binaries and runs it.
// Usage: bench_process --gaitsym BIN [--baseline BIN] --pendulum FILE [--chimpanzee FILE]
//                      [--runs N] [--pairs N] [--csv FILE] [--label TEXT]
#include <QFile>
#include <QFileInfo>
#include <QString>
#include <QSysInfo>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct ProcessRun {
    double wallSeconds = 0;
    double peakMegabytes = 0;
    double simulationSeconds = 0; // the summary line's CPUTimeSimulation
    bool ok = false;
};

// Runs the binary with its stdout discarded and its stderr read back, in the working folder.
ProcessRun runProcess(const std::string &binary, const std::vector<std::string> &arguments,
                      const std::string &folder)
{
    ProcessRun run;
    int pipeFds[2];
    if (pipe(pipeFds) != 0)
        return run;
    std::vector<std::string> args = {binary};
    args.insert(args.end(), arguments.begin(), arguments.end());
    std::vector<char *> argv;
    for (auto &a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        const int devnull = open("/dev/null", O_WRONLY);
        dup2(devnull, 1);
        dup2(pipeFds[1], 2);
        close(pipeFds[0]);
        if (chdir(folder.c_str()) != 0)
            _exit(127);
        execv(argv[0], argv.data());
        _exit(127);
    }
    close(pipeFds[1]);
    std::string err;
    char buffer[4096];
    ssize_t n;
    while ((n = read(pipeFds[0], buffer, sizeof buffer)) > 0)
        err.append(buffer, size_t(n));
    close(pipeFds[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    run.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.peakMegabytes = usage.ru_maxrss / 1024.0;
    run.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const size_t at = err.rfind("CPUTimeSimulation: ");
    if (at != std::string::npos)
        run.simulationSeconds = std::atof(err.c_str() + at + 19);
    return run;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

} // namespace

int main(int argc, char **argv)
{
    std::string binary, baseline, pendulum, chimpanzee, csv, label;
    int runs = 20, pairs = 5;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i], v = argv[i + 1];
        if (a == "--gaitsym")
            binary = v;
        else if (a == "--baseline")
            baseline = v;
        else if (a == "--pendulum")
            pendulum = v;
        else if (a == "--chimpanzee")
            chimpanzee = v;
        else if (a == "--runs")
            runs = std::max(1, std::atoi(v.c_str()));
        else if (a == "--pairs")
            pairs = std::max(1, std::atoi(v.c_str()));
        else if (a == "--csv")
            csv = v;
        else if (a == "--label")
            label = v;
    }
    if (binary.empty() || pendulum.empty()) {
        std::fprintf(stderr, "usage: bench_process --gaitsym BIN [--baseline BIN] --pendulum FILE "
                             "[--chimpanzee FILE] [--runs N] [--pairs N] [--csv FILE]\n");
        return 1;
    }
    // The runs happen in /tmp: every path absolute.
    auto absolute = [](std::string &path) {
        if (!path.empty())
            path = QFileInfo(QString::fromStdString(path)).absoluteFilePath().toStdString();
    };
    for (std::string *path : {&binary, &baseline, &pendulum, &chimpanzee})
        absolute(*path);
    std::vector<std::pair<std::string, std::string>> binaries = {{"gaitsym", binary}};
    if (!baseline.empty())
        binaries.push_back({"baseline", baseline});
    std::string rows = "binary,measure,median,min,unit\n";
    auto report = [&](const std::string &who, const std::string &what, std::vector<double> values,
                      const char *unit) {
        const double med = median(values), least = *std::min_element(values.begin(), values.end());
        std::printf("%-9s %-42s median %9.2f  min %9.2f %s\n", who.c_str(), what.c_str(), med,
                    least, unit);
        char line[256];
        std::snprintf(line, sizeof line, "%s,%s,%.3f,%.3f,%s\n", who.c_str(), what.c_str(), med,
                      least, unit);
        rows += line;
        return med;
    };

    // The pendulum: 10 steps of 1e-4 s, interleaved runs of each binary.
    const std::string folder = "/tmp";
    std::vector<std::vector<double>> wall(binaries.size()), memory(binaries.size());
    for (int r = 0; r < runs; ++r)
        for (size_t b = 0; b < binaries.size(); ++b) {
            const ProcessRun p = runProcess(binaries[b].second, {"-c", pendulum, "-ST", "0.001"}, folder);
            if (!p.ok) {
                std::fprintf(stderr, "bench_process: %s failed on the pendulum\n",
                             binaries[b].second.c_str());
                return 1;
            }
            wall[b].push_back(1000 * p.wallSeconds);
            memory[b].push_back(p.peakMegabytes);
        }
    std::vector<double> pendulumWall, pendulumMemory;
    for (size_t b = 0; b < binaries.size(); ++b) {
        pendulumWall.push_back(report(binaries[b].first, "pendulum 10 steps wall time", wall[b], "ms"));
        pendulumMemory.push_back(
            report(binaries[b].first, "pendulum 10 steps peak resident memory", memory[b], "MB"));
    }

    // The chimpanzee: whole process, and the whole less its own simulation time.
    std::vector<double> chimpWall, chimpOverhead;
    if (!chimpanzee.empty()) {
        std::vector<std::vector<double>> whole(binaries.size()), overhead(binaries.size());
        for (int r = 0; r < pairs; ++r)
            for (size_t b = 0; b < binaries.size(); ++b) {
                const ProcessRun p = runProcess(binaries[b].second, {"-c", chimpanzee}, folder);
                if (!p.ok) {
                    std::fprintf(stderr, "bench_process: %s failed on the chimpanzee\n",
                                 binaries[b].second.c_str());
                    return 1;
                }
                whole[b].push_back(1000 * p.wallSeconds);
                overhead[b].push_back(1000 * (p.wallSeconds - p.simulationSeconds));
            }
        for (size_t b = 0; b < binaries.size(); ++b) {
            chimpWall.push_back(
                report(binaries[b].first, "chimpanzee 10001 steps whole process", whole[b], "ms"));
            chimpOverhead.push_back(report(binaries[b].first,
                                           "chimpanzee start-up, parsing and building",
                                           overhead[b], "ms"));
        }
    }
    if (binaries.size() == 2) {
        std::printf("ratios (baseline / gaitsym): pendulum wall %.2f, memory %.2f", pendulumWall[1] / pendulumWall[0],
                    pendulumMemory[1] / pendulumMemory[0]);
        char line[256];
        std::snprintf(line, sizeof line, "ratio,pendulum wall,%.3f,,baseline/gaitsym\nratio,pendulum memory,%.3f,,baseline/gaitsym\n",
                      pendulumWall[1] / pendulumWall[0], pendulumMemory[1] / pendulumMemory[0]);
        rows += line;
        if (!chimpWall.empty()) {
            std::printf(", chimpanzee whole %.2f, start-up %.2f", chimpWall[1] / chimpWall[0],
                        chimpOverhead[1] / chimpOverhead[0]);
            std::snprintf(line, sizeof line, "ratio,chimpanzee whole,%.3f,,baseline/gaitsym\nratio,chimpanzee start-up,%.3f,,baseline/gaitsym\n",
                          chimpWall[1] / chimpWall[0], chimpOverhead[1] / chimpOverhead[0]);
            rows += line;
        }
        std::printf("\n");
    }
    if (!csv.empty()) {
        QFile f(QString::fromStdString(csv));
        if (f.open(QIODevice::WriteOnly | QIODevice::Append)) {
            f.write(("# " + label + (label.empty() ? "" : "; ") +
                     QSysInfo::prettyProductName().toStdString() + ", " +
                     QSysInfo::currentCpuArchitecture().toStdString() + "\n")
                        .c_str());
            f.write(rows.c_str());
        }
    }
    return 0;
}
