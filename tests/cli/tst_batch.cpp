// SPDX-License-Identifier: GPL-3.0-or-later
// `gaitsym batch`: every genome of a population through worker processes or MPI ranks. The same
// genome gives the bit-identical fitness whatever evaluates it (1, 2 or 4 workers, 1, 2 or 3
// ranks, again, or `gaitsym -m` alone); a batch killed half way and run again loses and
// duplicates no row; a results file of other inputs is refused; failed rows say why.
#include "CliTestSupport.h"
#include "TestRegistry.h"

#include <QCryptographicHash>
#include <QDir>
#include <QElapsedTimer>
#include <QMap>
#include <QStandardPaths>
#include <QThread>

#include <csignal>
#include <cstdio>
#include <vector>

using namespace clitest;

namespace {

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

QByteArray readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The bundled hopper (WorldStep, muscles, contacts) with a driver's first duration and value
// from the genome and a 0.1 s run (1001 steps).
QByteArray hopperTemplate(double timeLimit = 0.1)
{
    QByteArray text = readFile(GAITSYM_EXAMPLES_DIR "/hopper.xml");
    const QByteArray pairs = "DurationValuePairs=\"0.1719 0.000 0.1968 0.703 0.3770 0.458\"";
    const qsizetype at = text.indexOf(pairs);
    if (at < 0)
        qFatal("the hopper's driver has changed");
    text.replace(at, pairs.size(),
                 "DurationValuePairs=\"[[g(0)]] [[g(1)]] 0.1968 0.703 0.3770 0.458\"");
    text.replace("TimeLimit=\"3\"", "TimeLimit=\"" + QByteArray::number(timeLimit) + "\"");
    return text;
}

// QuickStep (whose constraint order ODE shuffles with its random generator) with contacts
// between two bodies and the floor; the genome sets the speeds and a tilt.
const char *kQuickStepTemplate = R"(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-3" ERP="0.2" CFM="1e-8"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="true" BMR="0"
 TimeLimit="0.8" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0" StepType="QuickStep"
 DistanceTravelledBodyID="Crate" FitnessType="DistanceTravelled"/>
<ENVIRONMENT Plane="0 0 1 0"/>
<BODY ID="Crate" Mass="1" MOI="0.01 0.01 0.01 0 0 0" Position="0 0 0.3" Quaternion="[[g(1)]]d 1 0.3 0"
 LinearVelocity="[[g(0)]] 0 0" AngularVelocity="0 0 0"/>
<GEOM ID="CrateBox" Type="Box" BodyID="Crate" Position="Crate 0 0 0" Quaternion="Crate 1 0 0 0"
 Dimensions="0.2 0.2 0.2" Mu="0.6"/>
<BODY ID="Ball" Mass="0.5" MOI="0.002 0.002 0.002 0 0 0" Position="0.5 0.05 0.4" Quaternion="1 0 0 0"
 LinearVelocity="[[-g(0)]] 0 0" AngularVelocity="0 0 0"/>
<GEOM ID="BallSphere" Type="Sphere" BodyID="Ball" Position="Ball 0 0 0" Quaternion="Ball 1 0 0 0"
 Radius="0.1" Mu="0.4" Bounce="0.3"/>
</GAITSYMODE>
)";

// One result line's fields by row: the columns after `row`, as written.
using Results = QMap<int, QStringList>;

Results readResults(const QString &path, QString *comment = nullptr)
{
    Results results;
    const QList<QByteArray> lines = readFile(path).split('\n');
    for (qsizetype i = 0; i < lines.size(); ++i) {
        if (i == 0 && comment)
            *comment = QString::fromUtf8(lines[i]);
        if (i < 2 || lines[i].isEmpty())
            continue;
        QStringList fields = QString::fromUtf8(lines[i]).split('\t');
        const int row = fields.takeFirst().toInt();
        if (results.contains(row))
            results[-row] = fields; // a duplicate, kept where a test sees it
        else
            results[row] = fields;
    }
    return results;
}

int resultLineCount(const QString &path)
{
    return int(readFile(path).count('\n')) - 2;
}

QString genomeFile(const QList<double> &genes)
{
    QString text = QString("-1\n%1\n").arg(genes.size());
    for (double g : genes) {
        char value[40];
        std::snprintf(value, sizeof value, "%.17g", g);
        text += QString(value) + " -10 10 0.1\n";
    }
    return text;
}

} // namespace

class TestBatch : public QObject {
    Q_OBJECT

private slots:
    void sameGenomeSameFitnessEverywhere_data()
    {
        QTest::addColumn<QByteArray>("modelTemplate");
        QTest::addColumn<QByteArray>("population");
        QTest::newRow("WorldStep hopper")
            << hopperTemplate()
            << QByteArray("0.1719 0.703\n0.17 0.6\n0.16,0.8\n0.18\t0.5\n0.15 0.7\n0.175 0.65\n");
        QTest::newRow("QuickStep with contacts")
            << QByteArray(kQuickStepTemplate)
            << QByteArray("1.5 10\n0.5 -20\n2 5\n# a comment\n\n1 30\n0.2 0\n2.5 -45\n");
    }
    void sameGenomeSameFitnessEverywhere()
    {
        QFETCH(QByteArray, modelTemplate);
        QFETCH(QByteArray, population);
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("t.xml"), modelTemplate));
        QVERIFY(writeFile(dir.filePath("p.tsv"), population));
        QMap<QString, Results> runs;
        auto batch = [&](const QString &name, const QStringList &extra) {
            const Run r = runGaitsym(QStringList{"batch", "-c", "t.xml", "--population", "p.tsv",
                                                 "--out", name + ".tsv"} +
                                         extra,
                                     dir.path());
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            runs[name] = readResults(dir.filePath(name + ".tsv"));
        };
        // The sanitizer build looks for memory errors, not for differences: it runs the
        // engines once each (1 and 2 workers, 2 ranks); the normal build runs every count.
        const bool sanitized = GAITSYM_SANITIZED;
        batch("jobs1", {"--jobs", "1"});
        batch("jobs2", {"--jobs", "2"});
        if (!sanitized) {
            batch("jobs4", {"--jobs", "4"});
            batch("jobs2-again", {"--jobs", "2"});
        }
        QVERIFY2(!mpirun().isEmpty(), "mpirun is not installed (tools/install-deps.sh installs "
                                      "openmpi-bin)");
        for (int ranks : sanitized ? std::vector<int>{2} : std::vector<int>{1, 2, 3}) {
            const QString name = QString("ranks%1").arg(ranks);
            const Run r = runMpi(
                ranks, {"batch", "-c", "t.xml", "--population", "p.tsv", "--out", name + ".tsv"},
                dir.path());
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            runs[name] = readResults(dir.filePath(name + ".tsv"));
        }
        const Results &reference = runs["jobs1"];
        QCOMPARE(reference.size(), 6);
        for (auto it = runs.cbegin(); it != runs.cend(); ++it) {
            QVERIFY2(it.value().keys() == reference.keys(), qPrintable(it.key()));
            for (int row : reference.keys())
                QVERIFY2(it.value()[row] == reference[row],
                         qPrintable(it.key() + QString(" row %1: ").arg(row) +
                                    it.value()[row].join(' ') + " against " +
                                    reference[row].join(' ')));
        }
        // Each genome alone, as GaitSym 2014's scripts run it: the same score and steps.
        int row = 0;
        for (const QByteArray &line : population.split('\n')) {
            const QByteArray genes = line.trimmed();
            if (genes.isEmpty() || genes.startsWith('#'))
                continue;
            if (++row > (sanitized ? 2 : 6))
                break;
            QList<double> values;
            for (const QByteArray &g : genes.simplified().replace(',', ' ').split(' '))
                values.append(g.toDouble());
            QVERIFY(writeFile(dir.filePath("g.txt"), genomeFile(values).toUtf8()));
            const Run alone = runGaitsym({"-m", "t.xml", "-c", "g.txt"}, dir.path());
            QVERIFY2(alone.exitCode == 0, qPrintable(alone.err));
            const QStringList f = lastSummaryLine(alone.err).split(' ', Qt::SkipEmptyParts);
            QCOMPARE(f.value(f.indexOf("Score:") + 1), reference[row].value(0));
            QCOMPARE(f.value(f.indexOf("Steps:") + 1), reference[row].value(3));
            QCOMPARE(f.value(f.indexOf("Time:") + 1), reference[row].value(2));
        }
        // The rows differ from each other: the genome reached the simulation.
        QVERIFY(reference[1].value(0) != reference[2].value(0));
    }

    void resultsFileNamesItsInputs()
    {
        QTemporaryDir dir;
        const QByteArray t = hopperTemplate(0.05), p = "0.1719 0.703\n0.17 0.6\n0.16 0.8\n";
        QVERIFY(writeFile(dir.filePath("t.xml"), t));
        QVERIFY(writeFile(dir.filePath("p.tsv"), p));
        const Run r = runGaitsym(
            {"batch", "-c", "t.xml", "--population", "p.tsv", "--out", "r.tsv", "--jobs", "2"},
            dir.path());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QList<QByteArray> lines = readFile(dir.filePath("r.tsv")).split('\n');
        QCOMPARE(lines.value(0),
                 "# gaitsym batch template_sha256=" +
                     QCryptographicHash::hash(t, QCryptographicHash::Sha256).toHex() +
                     " population_sha256=" +
                     QCryptographicHash::hash(p, QCryptographicHash::Sha256).toHex() +
                     " corrections=model");
        QCOMPARE(lines.value(1), QByteArray("row\tfitness\tend_reason\tsim_time\tsteps\t"
                                            "mechanical_energy\tmetabolic_energy\tmessage"));
        // In row order once finished; 0.05 s of 1e-4 s steps is 501 steps, as a plain run takes.
        QCOMPARE(lines.size(), 6);
        for (int i = 0; i < 3; ++i) {
            const QList<QByteArray> f = lines[2 + i].split('\t');
            QCOMPARE(f.size(), 8);
            QCOMPARE(f[0].toInt(), i + 1);
            QCOMPARE(f[2], QByteArray("time_limit"));
            QCOMPARE(f[4].toInt(), stepsToPass(0.05, 1e-4));
            // %.17g: the text reads back to the same double and prints the same.
            char again[40];
            std::snprintf(again, sizeof again, "%.17g", f[1].toDouble());
            QCOMPARE(QByteArray(again), f[1]);
        }
        QVERIFY(lines[5].isEmpty());
        QVERIFY2(r.err.contains("gaitsym batch: 3 rows in r.tsv"), qPrintable(r.err));
        // Without a terminal, no progress line rewritten in place.
        QVERIFY(!r.err.contains('\r'));
    }

    void killedBatchesContinueWithoutLossOrDuplicates_data()
    {
        QTest::addColumn<int>("signal");
        QTest::newRow("SIGTERM") << int(SIGTERM);
        QTest::newRow("SIGKILL") << int(SIGKILL);
    }
    void killedBatchesContinueWithoutLossOrDuplicates()
    {
        QFETCH(int, signal);
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("t.xml"), hopperTemplate(0.15)));
        QByteArray population;
        for (int i = 0; i < 16; ++i)
            population += QByteArray::number(0.15 + 0.002 * i) + " " +
                          QByteArray::number(0.5 + 0.02 * i) + "\n";
        QVERIFY(writeFile(dir.filePath("p.tsv"), population));
        const QStringList arguments = {"batch", "-c",     "t.xml", "--population", "p.tsv", "--out",
                                       "r.tsv", "--jobs", "2"};
        // The whole batch without a stop, for the values.
        const Run whole =
            runGaitsym(QStringList(arguments).replaceInStrings("r.tsv", "whole.tsv"), dir.path());
        QVERIFY2(whole.exitCode == 0, qPrintable(whole.err));
        const Results expected = readResults(dir.filePath("whole.tsv"));
        QCOMPARE(expected.size(), 16);

        QProcess p;
        p.setWorkingDirectory(dir.path());
        p.start(GAITSYM_BINARY, arguments);
        QVERIFY(p.waitForStarted());
        QElapsedTimer clock;
        clock.start();
        while (resultLineCount(dir.filePath("r.tsv")) < 4 && clock.elapsed() < 120000)
            QThread::msleep(5);
        QVERIFY2(resultLineCount(dir.filePath("r.tsv")) < 16, "the batch ended before the stop");
        ::kill(pid_t(p.processId()), signal);
        QVERIFY(p.waitForFinished(60000));
        if (signal == SIGTERM) {
            QCOMPARE(p.exitStatus(), QProcess::NormalExit);
            QCOMPARE(p.exitCode(), 128 + SIGTERM);
            QVERIFY(QString::fromUtf8(p.readAllStandardError())
                        .contains("the same command continues the batch"));
        } else {
            QCOMPARE(p.exitStatus(), QProcess::CrashExit);
        }
        // The workers went with it: the file does not grow any more.
        const int stoppedAt = resultLineCount(dir.filePath("r.tsv"));
        QThread::msleep(600);
        QCOMPARE(resultLineCount(dir.filePath("r.tsv")), stoppedAt);
        QVERIFY(stoppedAt >= 4 && stoppedAt < 16);
        const Results partial = readResults(dir.filePath("r.tsv"));
        QCOMPARE(partial.size(), stoppedAt); // no duplicate, no broken line

        const Run again = runGaitsym(arguments, dir.path());
        QVERIFY2(again.exitCode == 0, qPrintable(again.err));
        QVERIFY2(
            again.err.contains(QString("continuing r.tsv: %1 of 16 rows are done").arg(stoppedAt)),
            qPrintable(again.err));
        QVERIFY2(again.err.contains(QString("(%1 evaluated now").arg(16 - stoppedAt)),
                 qPrintable(again.err));
        const Results finished = readResults(dir.filePath("r.tsv"));
        QCOMPARE(finished.keys(), expected.keys());
        for (int row : expected.keys())
            QCOMPARE(finished[row], expected[row]);
        // A third run has nothing to do and changes nothing.
        const QByteArray before = readFile(dir.filePath("r.tsv"));
        QCOMPARE(runGaitsym(arguments, dir.path()).exitCode, 0);
        QCOMPARE(readFile(dir.filePath("r.tsv")), before);
    }

    void aDeadWorkerFailsOnlyItsRow()
    {
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("t.xml"), hopperTemplate(0.15)));
        QByteArray population;
        for (int i = 0; i < 10; ++i)
            population += QByteArray::number(0.15 + 0.002 * i) + " 0.6\n";
        QVERIFY(writeFile(dir.filePath("p.tsv"), population));
        QProcess p;
        p.setWorkingDirectory(dir.path());
        p.start(GAITSYM_BINARY,
                {"batch", "-c", "t.xml", "--population", "p.tsv", "--out", "r.tsv", "--jobs", "2"});
        QVERIFY(p.waitForStarted());
        QElapsedTimer clock;
        clock.start();
        while (resultLineCount(dir.filePath("r.tsv")) < 2 && clock.elapsed() < 120000)
            QThread::msleep(5);
        // One of the batch's worker processes dies (as a crash would end it).
        const QString pid = QString::number(p.processId());
        const QList<QByteArray> children =
            readFile("/proc/" + pid + "/task/" + pid + "/children").simplified().split(' ');
        QVERIFY2(children.size() == 2, children.join(' ').constData());
        QCOMPARE(::kill(pid_t(children[0].toInt()), SIGKILL), 0);
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitCode(), 0);
        const Results results = readResults(dir.filePath("r.tsv"));
        QCOMPARE(results.size(), 10);
        int failed = 0;
        for (const QStringList &fields : results) {
            if (fields.value(1) != "worker_failed")
                continue;
            ++failed;
            QCOMPARE(fields.value(0), "nan");
            QVERIFY2(fields.value(6).contains("ended with signal 9"), qPrintable(fields.join(' ')));
        }
        QCOMPARE(failed, 1);
    }

    void otherInputsAreRefused()
    {
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("t.xml"), hopperTemplate(0.02)));
        QVERIFY(writeFile(dir.filePath("p.tsv"), "0.1719 0.703\n0.17 0.6\n"));
        const QStringList arguments = {"batch", "-c",    "t.xml", "--population",
                                       "p.tsv", "--out", "r.tsv"};
        QCOMPARE(runGaitsym(arguments, dir.path()).exitCode, 0);
        const QByteArray results = readFile(dir.filePath("r.tsv"));
        QVERIFY(writeFile(dir.filePath("t.xml"), hopperTemplate(0.03)));
        const Run changed = runGaitsym(arguments, dir.path());
        QCOMPARE(changed.exitCode, 1);
        QVERIFY2(changed.err.contains("r.tsv:1: this results file was not made from the same "
                                      "template, population and corrections"),
                 qPrintable(changed.err));
        QCOMPARE(readFile(dir.filePath("r.tsv")), results);
        QVERIFY(writeFile(dir.filePath("t.xml"), hopperTemplate(0.02)));
        QVERIFY(writeFile(dir.filePath("p.tsv"), "0.1719 0.703\n0.17 0.61\n"));
        QCOMPARE(runGaitsym(arguments, dir.path()).exitCode, 1);
        QVERIFY(writeFile(dir.filePath("p.tsv"), "0.1719 0.703\n0.17 0.6\n"));
        QCOMPARE(runGaitsym(arguments + QStringList{"--corrections", "all"}, dir.path()).exitCode,
                 1);
        QCOMPARE(readFile(dir.filePath("r.tsv")), results);
        QCOMPARE(runGaitsym(arguments, dir.path()).exitCode, 0);
    }

    void failedRowsSayWhy()
    {
        QTemporaryDir dir;
        // g(0) is a mass: a negative one cannot be built; g(1) > 1 reaches for g(5).
        QString text = QString::fromUtf8(kModel);
        text.replace("%GLOBAL%", "").replace("%EXTRA%", "");
        text.replace("Mass=\"1\"", "Mass=\"[[g(0)]]\"");
        text.replace("LinearVelocity=\"1 0 0\"",
                     "LinearVelocity=\"[[if(g(1) > 1, g(5), 1)]] 0 0\"");
        QVERIFY(writeFile(dir.filePath("t.xml"), text.toUtf8()));
        QVERIFY(writeFile(dir.filePath("p.tsv"), "2 0\n-1 0\n2 0 7\n2 3\n"));
        const Run r = runGaitsym(
            {"batch", "-c", "t.xml", "--population", "p.tsv", "--out", "r.tsv"}, dir.path());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const Results results = readResults(dir.filePath("r.tsv"));
        QCOMPARE(results.size(), 4);
        QCOMPARE(results[1].value(1), "time_limit");
        // Slid at 1 m/s from x = 0 for as many 1e-3 s steps as it takes to pass 0.5 s.
        const int steps = stepsToPass(0.5, 1e-3);
        QCOMPARE(results[1].value(3).toInt(), steps);
        QVERIFY(std::abs(results[1].value(0).toDouble() - steps * 1e-3) < 1e-9);
        for (int row : {2, 3, 4})
            QCOMPARE(results[row].value(0), "nan");
        QVERIFY2(results[2].value(1).endsWith("_error"), qPrintable(results[2].join(' ')));
        QVERIFY2(results[2].value(6).contains("t.xml:") && results[2].value(6).contains("Mass"),
                 qPrintable(results[2].join(' ')));
        QCOMPARE(results[3].value(1), "gene_count");
        QCOMPARE(results[3].value(6), "p.tsv:3: this row has 3 genes where row 1 has 2");
        QCOMPARE(results[4].value(1), "substitution_error");
        QVERIFY2(results[4].value(6).contains("g(5)"), qPrintable(results[4].join(' ')));
        // No tab or line break inside a message: every line has its 8 columns.
        for (const QByteArray &line : readFile(dir.filePath("r.tsv")).split('\n').mid(2))
            QVERIFY(line.isEmpty() || line.count('\t') == 7);
        QVERIFY2(r.err.contains("3 failed"), qPrintable(r.err));
    }

    void theTemplatesOutputsAreNotWritten()
    {
        QTemporaryDir dir;
        const QString model =
            writeModel(dir, "OutputModelStateFilename=\"state.xml\" OutputModelStateAtTime=\"0.1\" "
                            "OutputKinematicsFile=\"kin.txt\"");
        QFile::rename(model, dir.filePath("t.xml"));
        QVERIFY(writeFile(dir.filePath("p.tsv"), "1\n2\n3\n"));
        const Run r = runGaitsym(
            {"batch", "-c", "t.xml", "--population", "p.tsv", "--out", "r.tsv"}, dir.path());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(r.err.count("a batch writes no model state, kinematics, dump or score files"), 1);
        QVERIFY(r.err.contains("OutputModelStateFilename=\"state.xml\""));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList({"p.tsv", "r.tsv", "t.xml"}));
        QCOMPARE(readResults(dir.filePath("r.tsv")).size(), 3);
    }

    void optionsAreCheckedAndListed()
    {
        const Run help = runGaitsym({"batch", "--help"});
        QCOMPARE(help.exitCode, 0);
        for (const char *option :
             {"--population FILE", "--out FILE", "-j, --jobs N", "--corrections LIST",
              "--allow-model-paths", "--max-file-size", "mpirun -np K gaitsym batch"})
            QVERIFY2(help.out.contains(option), option);
        QVERIFY(runGaitsym({"--help"}).out.contains("gaitsym batch -c TEMPLATE.xml"));
        const Run unknown = runGaitsym({"batch", "-s", "score.bin"});
        QCOMPARE(unknown.exitCode, 1);
        QVERIFY2(unknown.err.contains("gaitsym batch has no option -s"), qPrintable(unknown.err));
        const Run noPopulation = runGaitsym({"batch", "-c", "t.xml", "--out", "r.tsv"});
        QCOMPARE(noPopulation.exitCode, 1);
        QVERIFY(noPopulation.err.contains("--population FILE"));
        QCOMPARE(
            runGaitsym({"batch", "-c", "t.xml", "--population", "p", "--out", "r", "--jobs", "0"})
                .exitCode,
            1);
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("t.xml"), hopperTemplate(0.02)));
        QVERIFY(writeFile(dir.filePath("p.tsv"), "0.17 x\n"));
        const Run bad = runGaitsym(
            {"batch", "-c", "t.xml", "--population", "p.tsv", "--out", "r.tsv"}, dir.path());
        QCOMPARE(bad.exitCode, 1);
        QVERIFY2(bad.err.contains("p.tsv:1:"), qPrintable(bad.err));
        QVERIFY(!QFile::exists(dir.filePath("r.tsv")));
    }
};

GAITSYM_REGISTER_TEST(TestBatch)
#include "tst_batch.moc"
