// SPDX-License-Identifier: GPL-3.0-or-later
// bench_step: steps per second of a model and the share of step() wall time spent outside ODE's
// world step (collision detection counted as ours), with dumps off. Prints figures; never fails
// on speed. Usage: bench_step [model.xml ...] [--seconds S] [--csv FILE] [--corrections LIST]
// (the corrections in force for every model, overriding GLOBAL Corrections).
#include "config/ModelDescription.h"
#include "sim/Simulation.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QSysInfo>

#include <chrono>
#include <cstdio>
#include <iostream>

using namespace gaitsym;

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    std::vector<std::string> models;
    double seconds = 3;
    std::string csv;
    ParseOptions options;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--seconds" && i + 1 < argc)
            seconds = std::atof(argv[++i]);
        else if (a == "--corrections" && i + 1 < argc) {
            std::string error;
            options.corrections = parseCorrections(argv[++i], error);
            if (!options.corrections) {
                std::cerr << "bench_step: " << error << "\n";
                return 1;
            }
        }
        else if (a == "--csv" && i + 1 < argc)
            csv = argv[++i];
        else
            models.push_back(a);
    }
    if (models.empty())
        for (const char *name : {"walker.xml", "hopper.xml"})
            models.push_back(std::string(GAITSYM_RESOURCE_DIR "/examples/walker/") + name);

    std::string rows = "model,corrections,steps,wall_s,steps_per_s,outside_world_step_share\n";
    for (const auto &path : models) {
        ModelDescription d = parseModelFile(path, options);
        if (d.diagnostics.hasErrors()) {
            std::cerr << d.diagnostics.formatAll();
            return 1;
        }
        // Run repeatedly from the start until the wall-time budget is used.
        long long steps = 0;
        Simulation::StepTimings total;
        const auto start = std::chrono::steady_clock::now();
        while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
               seconds) {
            Simulation sim(d, SimulationOptions());
            sim.setProfiling(true);
            while (!sim.shouldQuit() && steps < 100000000) {
                sim.step();
                ++steps;
                if (sim.testForCatastrophe())
                    break;
                if ((steps & 1023) == 0 &&
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                            .count() >= seconds)
                    break;
            }
            total.stepSeconds += sim.timings().stepSeconds;
            total.worldStepSeconds += sim.timings().worldStepSeconds;
        }
        const double share = (total.stepSeconds - total.worldStepSeconds) / total.stepSeconds;
        char line[512];
        const std::string name = QFileInfo(QString::fromStdString(path)).fileName().toStdString();
        const std::string corrections = d.corrections.text();
        std::snprintf(line, sizeof line, "%s,%s,%lld,%.3f,%.0f,%.4f\n", name.c_str(),
                      corrections.c_str(), steps, total.stepSeconds, steps / total.stepSeconds,
                      share);
        rows += line;
        std::printf("%s (corrections: %s): %lld steps, %.0f steps/s, %.1f%% of step() outside "
                    "the ODE world step\n",
                    path.c_str(), d.corrections.displayText().c_str(), steps,
                    steps / total.stepSeconds, 100 * share);
    }
    if (!csv.empty()) {
        QFile f(QString::fromStdString(csv));
        if (f.open(QIODevice::WriteOnly | QIODevice::Append)) {
            f.write(("# " + QSysInfo::prettyProductName().toStdString() + ", " +
                     QSysInfo::currentCpuArchitecture().toStdString() + "\n")
                        .c_str());
            f.write(rows.c_str());
        }
    }
    return 0;
}
