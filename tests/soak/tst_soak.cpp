// SPDX-License-Identifier: GPL-3.0-or-later
// Soak: the shared chimpanzee model simulated for 20 s in one process. In the sanitizer build
// nothing may leak or trip a sanitizer; in the normal build memory must stay flat: the peak
// resident set (VmHWM) at 20 s within 5% of the peak at 5 s. (Memory is not compared under
// AddressSanitizer, whose quarantine of freed memory grows on its own.)
#include "config/ModelDescription.h"
#include "sim/Simulation.h"

#include <QCoreApplication>
#include <QFile>
#include <QTest>

#include <fstream>
#include <string>

namespace {

// The peak resident set of this process in kB (VmHWM in /proc/self/status), 0 if unknown.
long long peakResidentKilobytes()
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0)
            return std::stoll(line.substr(6));
    return 0;
}

// The number of steps that pass a time limit, adding the step to the time as the simulation does.
long long stepsToPass(double limit, double h)
{
    double t = 0;
    long long n = 0;
    while (!(t > limit)) {
        t += h;
        ++n;
    }
    return n;
}

} // namespace

class TestSoak : public QObject {
    Q_OBJECT

private slots:
    void chimpanzeeRunsTwentySecondsWithFlatMemory()
    {
        using namespace gaitsym;
        const std::string path = GAITSYM_SHARED_DIR "/models/chimpanzee/model.xml";
        if (!QFile::exists(QString::fromStdString(path)))
            QSKIP("the shared chimpanzee model is not present");
        const ModelDescription model = parseModelFile(path, ParseOptions());
        QVERIFY2(!model.diagnostics.hasErrors(), model.diagnostics.formatAll().c_str());
        SimulationOptions options;
        options.simulationTimeLimit = 20; // as -ST 20 does; the file's TimeLimit is 1 s
        Simulation sim(model, options);
        long long peakAt5 = 0;
        while (!sim.shouldQuit()) {
            sim.step();
            if (sim.testForCatastrophe())
                break;
            if (peakAt5 == 0 && sim.time() >= 5)
                peakAt5 = peakResidentKilobytes();
        }
        const long long peakAt20 = peakResidentKilobytes();
        // All 20 s were simulated: no abort, energy limit or numerical failure ended it early.
        QCOMPARE(sim.endReason(), std::string("time limit"));
        QCOMPARE(sim.stepCount(), stepsToPass(20, sim.stepSize()));
        qInfo("steps %lld, peak resident set %lld kB at 5 s and %lld kB at 20 s", sim.stepCount(),
              peakAt5, peakAt20);
        QVERIFY(peakAt5 > 0);
#if !GAITSYM_SANITIZED
        QVERIFY2(peakAt20 <= peakAt5 + peakAt5 / 20,
                 qPrintable(QString("%1 kB at 5 s, %2 kB at 20 s").arg(peakAt5).arg(peakAt20)));
#endif
    }
};

QTEST_GUILESS_MAIN(TestSoak)
#include "tst_soak.moc"
