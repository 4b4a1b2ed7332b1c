// SPDX-License-Identifier: GPL-3.0-or-later
// bench_muscles: the per-step cost of 100 MinettiAlexanderComplete muscles on NPoint straps, as
// time per muscle-step and as a share of the step, against the same model without muscles.
// Prints figures; never fails on speed. Usage: bench_muscles [--seconds S] [--csv FILE]
#include "config/ModelDescription.h"
#include "sim/Simulation.h"

#include <QCoreApplication>
#include <QFile>

#include <chrono>
#include <cstdio>
#include <string>

using namespace gaitsym;

namespace {

std::string buildModel(int muscles)
{
    std::string m = R"(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false" BMR="0"
 TimeLimit="0" DistanceTravelledBodyID="Arm" FitnessType="DistanceTravelled"/>
<BODY ID="Base" Mass="5" MOI="0.05 0.05 0.05 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Weld" Type="Fixed" Body1ID="Base" Body2ID="World"/>
<BODY ID="Arm" Mass="1" MOI="0.001 0.01 0.01 0 0 0" Position="0.15 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Elbow" Type="Hinge" Body1ID="Arm" Body2ID="Base" HingeAnchor="World 0 0 1" HingeAxis="World 0 1 0"
 ParamLoStop="-1" ParamHiStop="1"/>
)";
    char line[2048];
    for (int i = 0; i < muscles; ++i) {
        const double y = -0.05 + 0.1 * i / muscles;
        std::snprintf(line, sizeof line,
                      "<MUSCLE ID=\"M%03d\" Type=\"MinettiAlexanderComplete\" Strap=\"NPoint\" "
                      "OriginBodyID=\"Base\" Origin=\"Base 0 %.6f 0.3\" ViaPoint0BodyID=\"Base\" "
                      "ViaPoint0=\"Base 0.02 %.6f 0.2\" ViaPoint1BodyID=\"Arm\" ViaPoint1=\"Arm -0.1 %.6f 0.05\" "
                      "InsertionBodyID=\"Arm\" Insertion=\"Arm -0.05 %.6f 0\" PCA=\"0.00001\" "
                      "FibreLength=\"0.1\" ForcePerUnitArea=\"300000\" VMaxFactor=\"8\" "
                      "ActivationK=\"0.17\" Width=\"0.5\" TendonLength=\"-1\" SerialStrainAtFmax=\"0.06\" "
                      "SerialStrainRateAtFmax=\"0\" SerialStrainModel=\"Square\" ParallelStrainAtFmax=\"0.6\" "
                      "ParallelStrainRateAtFmax=\"0\" ParallelStrainModel=\"Square\" "
                      "ActivationKinetics=\"false\"/>\n"
                      "<DRIVER ID=\"D%03d\" Type=\"Cyclic\" TargetID=\"M%03d\" "
                      "DurationValuePairs=\"0.2 0.1 0.2 0.4\" LinearInterpolation=\"true\"/>\n",
                      i, y, y, y, y, i, i);
        m += line;
    }
    return m + "</GAITSYMODE>\n";
}

double secondsPerStep(const ModelDescription &d, long long steps, double &outsideShare)
{
    Simulation sim(d, SimulationOptions());
    sim.setProfiling(true);
    for (long long i = 0; i < steps; ++i)
        sim.step();
    outsideShare = 1 - sim.timings().worldStepSeconds / sim.timings().stepSeconds;
    return sim.timings().stepSeconds / double(steps);
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    long long steps = 20000;
    std::string csv;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--steps" && i + 1 < argc)
            steps = std::atoll(argv[++i]);
        else if (a == "--csv" && i + 1 < argc)
            csv = argv[++i];
    }
    const int muscles = 100;
    ModelDescription with = parseModelText(buildModel(muscles), "bench.xml", ParseOptions());
    ModelDescription without = parseModelText(buildModel(0), "bench.xml", ParseOptions());
    if (with.diagnostics.hasErrors() || without.diagnostics.hasErrors()) {
        std::fputs((with.diagnostics.formatAll() + without.diagnostics.formatAll()).c_str(), stderr);
        return 1;
    }
    double shareWith = 0, shareWithout = 0;
    // Alternate the two runs so that machine noise affects both alike.
    double tWith = 0, tWithout = 0;
    for (int round = 0; round < 3; ++round) {
        tWithout += secondsPerStep(without, steps, shareWithout);
        tWith += secondsPerStep(with, steps, shareWith);
    }
    tWith /= 3;
    tWithout /= 3;
    const double perMuscleStep = (tWith - tWithout) / muscles;
    const double share = (tWith - tWithout) / tWith;
    std::printf("100 MinettiAlexanderComplete muscles on NPoint straps: %.3f us per step with, "
                "%.3f us without; %.1f ns per muscle-step; muscles are %.1f%% of the step\n",
                tWith * 1e6, tWithout * 1e6, perMuscleStep * 1e9, 100 * share);
    if (!csv.empty()) {
        QFile f(QString::fromStdString(csv));
        if (f.open(QIODevice::WriteOnly | QIODevice::Append)) {
            char row[256];
            std::snprintf(row, sizeof row,
                          "muscles,%d,step_us_with,%.3f,step_us_without,%.3f,ns_per_muscle_step,%.1f,"
                          "muscle_share,%.4f\n",
                          muscles, tWith * 1e6, tWithout * 1e6, perMuscleStep * 1e9, share);
            f.write(row);
        }
    }
    return 0;
}
