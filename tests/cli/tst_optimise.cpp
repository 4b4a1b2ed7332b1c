// SPDX-License-Identifier: GPL-3.0-or-later
// `gaitsym optimise`: pagmo2's algorithms find a known optimum (a ball launched to hit a
// target), a run stopped and resumed reaches the same genomes bit for bit as one that was not,
// the best genome replayed with -m scores what the log says, the worker count changes nothing,
// and bad inputs are refused with what was expected.
#include "BallModel.h"
#include "CliTestSupport.h"
#include "TestRegistry.h"

#include <QDir>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QThread>

#include <csignal>
#include <cstdio>
#include <cstring>

using namespace clitest;
using namespace gaitsym::test;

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

struct Folder {
    QTemporaryDir dir;
    Folder()
    {
        writeFile(dir.filePath("ball.xml"), ballTemplate());
        writeFile(dir.filePath("start.txt"), kBallStartGenome);
    }
    QString path(const QString &name) const { return dir.filePath(name); }
};

Run optimise(const Folder &f, const QString &algorithm, const QString &out, int generations,
             const QStringList &extra = {})
{
    return runGaitsym(QStringList{"optimise", "-c", "ball.xml", "--genome", "start.txt",
                                  "--algorithm", algorithm, "--output-dir", out, "--generations",
                                  QString::number(generations)} +
                          extra,
                      f.dir.path(), 600000);
}

// The log's rows, each split at its tabs.
QList<QStringList> logRows(const QString &path)
{
    QList<QStringList> rows;
    for (const QByteArray &line : readFile(path).split('\n')) {
        if (line.isEmpty() || line.startsWith('#') || line.startsWith("generation"))
            continue;
        rows << QString::fromUtf8(line).split('\t');
    }
    return rows;
}

// The rows without elapsed_s (the only column that may differ between equal runs).
QList<QStringList> withoutTime(QList<QStringList> rows)
{
    for (QStringList &r : rows)
        r.removeLast();
    return rows;
}

QList<double> genomeValues(const QString &path)
{
    QList<double> values;
    const QStringList lines = QString::fromUtf8(readFile(path)).split('\n', Qt::SkipEmptyParts);
    for (int i = 2; i < lines.size(); ++i)
        values << lines[i].split('\t').first().toDouble();
    return values;
}

} // namespace

class TestOptimise : public QObject {
    Q_OBJECT

private slots:
    void startGenomeAtTheOptimumScoresZero()
    {
        // The target is where (2, 3) puts the ball: the optimum scores 0 (to rounding).
        Folder f;
        QVERIFY(writeFile(f.path("optimum.txt"), "-1\n2\n2 0 5 0.5\n3 0 5 0.5\n"));
        const Run r =
            runGaitsym({"-m", "ball.xml", "-c", "optimum.txt", "-s", "s.bin"}, f.dir.path());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QByteArray bytes = readFile(f.path("s.bin"));
        QCOMPARE(bytes.size(), 8);
        double score = 0;
        std::memcpy(&score, bytes.data(), 8);
        QVERIFY2(std::abs(score) < 1e-9, qPrintable(QString::number(score, 'g', 17)));
    }

    void cmaesAndDeFindTheKnownOptimum_data()
    {
        QTest::addColumn<QString>("algorithm");
        QTest::newRow("cmaes") << "cmaes";
        QTest::newRow("de") << "de";
    }
    void cmaesAndDeFindTheKnownOptimum()
    {
        QFETCH(QString, algorithm);
        Folder f;
        // 32 individuals: the initial population and 92 generations are 2976 evaluations.
        QElapsedTimer timer;
        timer.start();
        const Run r = optimise(f, algorithm, "run", 92, {"--seed", "1", "--jobs", "2"});
        const qint64 ms = timer.elapsed();
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QList<QStringList> rows = logRows(f.path("run/convergence.tsv"));
        QCOMPARE(rows.size(), 93);
        QVERIFY(rows.last()[1].toLongLong() <= 3000);
        const QList<double> best = genomeValues(f.path("run/best.txt"));
        QCOMPARE(best.size(), 2);
        qInfo("%s: best (%.9f, %.9f), score %s, %lld evaluations, %lld ms", qPrintable(algorithm),
              best[0], best[1], qPrintable(rows.last()[2]), rows.last()[1].toLongLong(), ms);
        QVERIFY2(std::abs(best[0] - 2) < 1e-3 && std::abs(best[1] - 3) < 1e-3,
                 qPrintable(QString("%1 %2").arg(best[0], 0, 'g', 12).arg(best[1], 0, 'g', 12)));
        // The recording pass predicted every genome the algorithm asked for.
        QVERIFY2(r.err.contains(", 0 scored in-process"), qPrintable(r.err));
    }

    void convergenceLogHasTheFixedFormat()
    {
        Folder f;
        const Run r = optimise(f, "sga", "run", 4, {"--population-size", "10", "--seed", "7"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QString dir = f.path("run");
        const QStringList lines =
            QString::fromUtf8(readFile(dir + "/convergence.tsv")).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines[0], QString("# gaitsym optimise"));
        QVERIFY(lines.contains("# template: " + QFileInfo(f.path("ball.xml")).absoluteFilePath()));
        QVERIFY(lines.contains("# genome: " + QFileInfo(f.path("start.txt")).absoluteFilePath()));
        QVERIFY(lines.contains("# algorithm: sga"));
        QVERIFY(lines.contains("# seed: 7"));
        QVERIFY(lines.contains("# score: maximised (pagmo minimises its negative)"));
        QVERIFY(lines.contains("generation\tevaluations\tbest\tmean\tworst\telapsed_s"));
        const QList<QStringList> rows = logRows(dir + "/convergence.tsv");
        QCOMPARE(rows.size(), 5);
        double lastBest = -INFINITY;
        for (int g = 0; g < rows.size(); ++g) {
            QCOMPARE(rows[g].size(), 6);
            QCOMPARE(rows[g][0].toInt(), g);
            // Cumulative: the 10 of the initial population, then each generation's new
            // offspring (a genome repeated within a generation is scored once).
            const int evaluations = rows[g][1].toInt();
            QVERIFY(g == 0 ? evaluations == 10
                           : evaluations >= rows[g - 1][1].toInt() && evaluations <= 10 * (g + 1));
            const double best = rows[g][2].toDouble();
            QVERIFY(best >= lastBest);
            QVERIFY(rows[g][3].toDouble() <= best &&
                    rows[g][4].toDouble() <= rows[g][3].toDouble());
            lastBest = best;
            char name[32];
            std::snprintf(name, sizeof name, "/generation-%04d", g);
            QVERIFY(QFile::exists(dir + name + ".txt") && QFile::exists(dir + name + ".xml"));
        }
        QCOMPARE(readFile(dir + "/generation-0004.txt"), readFile(dir + "/best.txt"));
        QCOMPARE(readFile(dir + "/generation-0004.xml"), readFile(dir + "/best.xml"));
        // Only the listed files (no dumps, score files or temporaries).
        QStringList names = QDir(dir).entryList(QDir::Files);
        names.sort();
        QStringList expected{"best.txt", "best.xml", "checkpoint.bin", "convergence.tsv"};
        for (int g = 0; g <= 4; ++g)
            expected << QString("generation-%1.txt").arg(g, 4, 10, QChar('0'))
                     << QString("generation-%1.xml").arg(g, 4, 10, QChar('0'));
        expected.sort();
        QCOMPARE(names, expected);
        QVERIFY2(r.err.contains(", 0 scored in-process"), qPrintable(r.err));
        QVERIFY(r.err.contains("gaitsym optimise: generation 4 of 4: best"));
    }

    void bestGenomeReplaysToTheLoggedScoreBitForBit()
    {
        Folder f;
        const Run r = optimise(f, "cmaes", "run", 15, {"--jobs", "2"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QList<QStringList> rows = logRows(f.path("run/convergence.tsv"));
        const double logged = std::strtod(rows.last()[2].toLatin1().constData(), nullptr);
        for (const QStringList &args :
             {QStringList{"-m", "ball.xml", "-c", "run/best.txt", "-s", "a.bin"},
              QStringList{"-c", "run/best.xml", "-s", "b.bin"},
              QStringList{"-m", "ball.xml", "-c", "run/generation-0015.txt", "-s", "c.bin"}}) {
            const Run replay = runGaitsym(args, f.dir.path());
            QVERIFY2(replay.exitCode == 0, qPrintable(replay.err));
            const QByteArray bytes = readFile(f.path(args.last()));
            QCOMPARE(bytes.size(), 8);
            QVERIFY2(std::memcmp(bytes.data(), &logged, 8) == 0, qPrintable(args.join(' ')));
        }
    }

    void resultsDoNotDependOnTheWorkerCount()
    {
        for (const char *algorithm : {"cmaes", "de", "sga", "pso"}) {
            Folder f;
            const Run one = optimise(f, algorithm, "one", 6, {"--jobs", "1"});
            const Run two = optimise(f, algorithm, "two", 6, {"--jobs", "2"});
            QVERIFY2(one.exitCode == 0 && two.exitCode == 0, qPrintable(one.err + two.err));
            QCOMPARE(withoutTime(logRows(f.path("one/convergence.tsv"))),
                     withoutTime(logRows(f.path("two/convergence.tsv"))));
            QCOMPARE(readFile(f.path("one/best.txt")), readFile(f.path("two/best.txt")));
            QCOMPARE(readFile(f.path("one/best.xml")), readFile(f.path("two/best.xml")));
        }
    }

    void mpiRanksGiveTheSameRunAsWorkers()
    {
        QVERIFY2(!QStandardPaths::findExecutable("mpirun").isEmpty(),
                 "mpirun is not installed (tools/install-deps.sh installs openmpi-bin)");
        for (const QString &algorithm : {QString("de"), QString("pso")}) {
            Folder f;
            const Run workers = optimise(f, algorithm, "workers", 6, {"--jobs", "1"});
            QVERIFY2(workers.exitCode == 0, qPrintable(workers.err));
            const QList<QStringList> reference =
                withoutTime(logRows(f.path("workers/convergence.tsv")));
            QCOMPARE(reference.size(), 7);
            const QStringList common{"optimise",  "-c",          "ball.xml", "--genome",
                                     "start.txt", "--algorithm", algorithm};
            for (int ranks : {1, 2, 3}) {
                const QString out = QString("ranks%1").arg(ranks);
                const Run r =
                    runMpi(ranks, common + QStringList{"--output-dir", out, "--generations", "6"},
                           f.dir.path());
                QVERIFY2(!r.crashed && r.exitCode == 0, qPrintable(r.err));
                QCOMPARE(withoutTime(logRows(f.path(out + "/convergence.tsv"))), reference);
                QCOMPARE(readFile(f.path(out + "/best.txt")), readFile(f.path("workers/best.txt")));
            }
            // A run resumed under mpirun: the ranks take the template from the checkpoint.
            const Run first =
                runMpi(2, common + QStringList{"--output-dir", "split", "--generations", "2"},
                       f.dir.path());
            QVERIFY2(first.exitCode == 0, qPrintable(first.err));
            const Run rest =
                runMpi(2, {"optimise", "--resume", "split", "--generations", "6"}, f.dir.path());
            QVERIFY2(rest.exitCode == 0, qPrintable(rest.err));
            QCOMPARE(withoutTime(logRows(f.path("split/convergence.tsv"))), reference);
        }
    }

    void resumeWithMoreGenerationsMatchesAnUnbrokenRun_data()
    {
        QTest::addColumn<QString>("algorithm");
        for (const char *a : {"cmaes", "de", "sga", "pso"})
            QTest::newRow(a) << a;
    }
    void resumeWithMoreGenerationsMatchesAnUnbrokenRun()
    {
        QFETCH(QString, algorithm);
        Folder f;
        const Run whole = optimise(f, algorithm, "whole", 12);
        QVERIFY2(whole.exitCode == 0, qPrintable(whole.err));
        const Run first = optimise(f, algorithm, "split", 5);
        QVERIFY2(first.exitCode == 0, qPrintable(first.err));
        // A row written after the checkpoint (a run killed between the two) is dropped.
        {
            QFile log(f.path("split/convergence.tsv"));
            QVERIFY(log.open(QIODevice::Append));
            log.write("6\t999\t1\t1\t1\t0.5\n");
        }
        const Run rest = runGaitsym({"optimise", "--resume", "split", "--generations", "12"},
                                    f.dir.path(), 600000);
        QVERIFY2(rest.exitCode == 0, qPrintable(rest.err));
        QVERIFY(rest.err.contains("resuming"));
        QCOMPARE(withoutTime(logRows(f.path("split/convergence.tsv"))),
                 withoutTime(logRows(f.path("whole/convergence.tsv"))));
        QCOMPARE(readFile(f.path("split/best.txt")), readFile(f.path("whole/best.txt")));
        QCOMPARE(readFile(f.path("split/generation-0012.xml")),
                 readFile(f.path("whole/generation-0012.xml")));
        // Elapsed seconds go on from the checkpoint's.
        const QList<QStringList> rows = logRows(f.path("split/convergence.tsv"));
        QVERIFY(rows[6][5].toDouble() >= rows[5][5].toDouble());
    }

    void runStoppedBySignalResumesToTheSameBest_data()
    {
        QTest::addColumn<int>("signal");
        QTest::addColumn<QString>("algorithm");
        QTest::newRow("SIGTERM de") << int(SIGTERM) << "de";
        QTest::newRow("SIGKILL de") << int(SIGKILL) << "de";
        // pso_gen is stopped from inside its batch evaluator.
        QTest::newRow("SIGTERM pso") << int(SIGTERM) << "pso";
    }
    void runStoppedBySignalResumesToTheSameBest()
    {
        QFETCH(int, signal);
        QFETCH(QString, algorithm);
        Folder f;
        // The sanitizer build is some thirty times slower: fewer generations stop as far in.
        const int generations = GAITSYM_SANITIZED ? 30 : 80;
        const Run whole = optimise(f, algorithm, "whole", generations, {"--jobs", "2"});
        QVERIFY2(whole.exitCode == 0, qPrintable(whole.err));

        QProcess p;
        p.setWorkingDirectory(f.dir.path());
        p.start(GAITSYM_BINARY, {"optimise", "-c", "ball.xml", "--genome", "start.txt",
                                 "--algorithm", algorithm, "--output-dir", "cut", "--generations",
                                 QString::number(generations), "--jobs", "2"});
        QVERIFY(p.waitForStarted());
        // Stop it once some generations are logged.
        QElapsedTimer wait;
        wait.start();
        while (logRows(f.path("cut/convergence.tsv")).size() < 8 && wait.elapsed() < 60000)
            QThread::msleep(5);
        const int rowsBefore = int(logRows(f.path("cut/convergence.tsv")).size());
        QVERIFY2(rowsBefore >= 8 && rowsBefore < generations,
                 qPrintable(QString::number(rowsBefore)));
        ::kill(pid_t(p.processId()), signal);
        QVERIFY(p.waitForFinished(60000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        if (signal == SIGTERM) {
            QCOMPARE(p.exitStatus(), QProcess::NormalExit);
            QCOMPARE(p.exitCode(), 128 + SIGTERM);
            QVERIFY2(err.contains("gaitsym optimise --resume "), qPrintable(err));
        } else {
            QCOMPARE(p.exitStatus(), QProcess::CrashExit);
        }
        const int rowsAfter = int(logRows(f.path("cut/convergence.tsv")).size());
        QVERIFY(rowsAfter < generations + 1);

        const Run rest = runGaitsym({"optimise", "--resume", "cut", "--jobs", "1", "--generations",
                                     QString::number(generations)},
                                    f.dir.path(), 600000);
        QVERIFY2(rest.exitCode == 0, qPrintable(rest.err));
        QCOMPARE(withoutTime(logRows(f.path("cut/convergence.tsv"))),
                 withoutTime(logRows(f.path("whole/convergence.tsv"))));
        QCOMPARE(readFile(f.path("cut/best.txt")), readFile(f.path("whole/best.txt")));
        qInfo("stopped after %d logged generations; resumed to the same best", rowsAfter - 1);
    }

    void failedEvaluationsScoreTheWorstFiniteValue()
    {
        // A negative mass cannot be built: half the box fails.
        Folder f;
        QByteArray text = ballTemplate();
        text.replace("Mass=\"1\"", "Mass=\"[[g(2)]]\"");
        QVERIFY(writeFile(f.path("mass.xml"), text));
        QVERIFY(writeFile(f.path("mass.txt"), "-1\n3\n1 0 5 0.5\n1 0 5 0.5\n1 -1 1 0.5\n"));
        const Run r =
            runGaitsym({"optimise", "-c", "mass.xml", "--genome", "mass.txt", "--algorithm", "de",
                        "--output-dir", "run", "--generations", "3", "--population-size", "12"},
                       f.dir.path());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QList<QStringList> rows = logRows(f.path("run/convergence.tsv"));
        QCOMPARE(rows.first()[4], QString("-1.7976931348623157e+308"));
        QVERIFY(std::isfinite(rows.last()[2].toDouble()) && rows.last()[2].toDouble() > -1e300);
        static const QRegularExpression failed(", (\\d+) failed");
        const auto m = failed.match(r.err);
        QVERIFY2(m.hasMatch() && m.captured(1).toInt() > 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("the first failed evaluation: build_error") ||
                     r.err.contains("the first failed evaluation: parse_error"),
                 qPrintable(r.err));
    }

    void badInputsAreRefusedWithWhatWasExpected()
    {
        Folder f;
        struct Case {
            QStringList args;
            QString expected;
        };
        const QStringList base{"optimise",  "-c",           "ball.xml", "--genome",
                               "start.txt", "--output-dir", "run"};
        const QList<Case> cases = {
            {base + QStringList{"--algorithm", "simplex"},
             "there is no algorithm simplex (expected cmaes, de, sga or pso)"},
            {base + QStringList{"--algorithm", "cmaes", "--algorithm-option", "bogus=1"},
             "cmaes has no option bogus (its options: cc, cs, c1, cmu, sigma0, ftol, xtol)"},
            {base + QStringList{"--algorithm", "de", "--algorithm-option", "F=fast"},
             "--algorithm-option F=fast: expected a number"},
            {base + QStringList{"--algorithm", "de", "--algorithm-option", "F=3"},
             "pagmo2 refuses the options of de"},
            {base + QStringList{"--algorithm", "cmaes", "--algorithm-option", "memory=false"},
             "is set by gaitsym optimise"},
            {base + QStringList{"--algorithm", "de", "--algorithm-option", "F"},
             "--algorithm-option needs KEY=VALUE"},
            {QStringList{"optimise", "-c", "ball.xml", "--algorithm", "de", "--output-dir", "run"},
             "needs a start genome (--genome START.txt"},
            {QStringList{"optimise", "-c", "ball.xml", "--genome", "missing.txt", "--algorithm",
                         "de", "--output-dir", "run"},
             "cannot open the genome file: it does not exist"},
            {base + QStringList{"--algorithm", "de", "--population-size", "1"},
             "--population-size needs a population size (2 to 1000000)"},
            {base + QStringList{"--algorithm", "de", "--frobnicate"},
             "gaitsym optimise has no option --frobnicate"},
            {QStringList{"optimise", "--resume", "nowhere"}, "cannot read "},
        };
        for (const Case &c : cases) {
            const Run r = runGaitsym(c.args, f.dir.path());
            QVERIFY2(!r.crashed && r.exitCode == 1, qPrintable(c.args.join(' ') + "\n" + r.err));
            QVERIFY2(r.err.contains("gaitsym optimise: error: ") && r.err.contains(c.expected),
                     qPrintable(c.args.join(' ') + "\n" + r.err));
        }
        QVERIFY(!QFile::exists(f.path("run/convergence.tsv")));

        // A run's folder: not started again, and not resumed with other inputs.
        QVERIFY(optimise(f, "de", "run", 2).exitCode == 0);
        const Run again = optimise(f, "de", "run", 2);
        QCOMPARE(again.exitCode, 1);
        QVERIFY2(again.err.contains("holds a run already: --resume"), qPrintable(again.err));
        const Run otherAlgorithm = runGaitsym(
            {"optimise", "--resume", "run", "--algorithm", "cmaes", "--generations", "4"},
            f.dir.path());
        QCOMPARE(otherAlgorithm.exitCode, 1);
        QVERIFY2(otherAlgorithm.err.contains("was made with the algorithm de, not cmaes"),
                 qPrintable(otherAlgorithm.err));
        QByteArray other = ballTemplate();
        other.replace("TimeLimit=\"0.5005\"", "TimeLimit=\"0.6\"");
        QVERIFY(writeFile(f.path("other.xml"), other));
        const Run otherTemplate = runGaitsym(
            {"optimise", "--resume", "run", "-c", "other.xml", "--generations", "4"}, f.dir.path());
        QCOMPARE(otherTemplate.exitCode, 1);
        QVERIFY2(otherTemplate.err.contains("was made with the template") &&
                     otherTemplate.err.contains("other.xml"),
                 qPrintable(otherTemplate.err));
        // The same template edited in place is another template too.
        QVERIFY(writeFile(f.path("ball.xml"), other));
        const Run edited =
            runGaitsym({"optimise", "--resume", "run", "--generations", "4"}, f.dir.path());
        QCOMPARE(edited.exitCode, 1);
        QVERIFY2(edited.err.contains("was made with the template"), qPrintable(edited.err));
    }

    void helpListsEveryOption()
    {
        const Run r = runGaitsym({"optimise", "--help"});
        QCOMPARE(r.exitCode, 0);
        for (const char *option : {"-c, --config",
                                   "--genome",
                                   "--algorithm NAME",
                                   "--algorithm-option KEY=VALUE",
                                   "--output-dir",
                                   "--resume",
                                   "--population-size",
                                   "--generations",
                                   "-j, --jobs",
                                   "--seed",
                                   "--corrections",
                                   "--allow-model-paths",
                                   "cmaes",
                                   "de",
                                   "sga",
                                   "pso",
                                   "sigma0",
                                   "neighb_param",
                                   "param_s",
                                   "variant"})
            QVERIFY2(r.out.contains(option), option);
        QVERIFY(runGaitsym({"--help"}).out.contains("gaitsym optimise --help"));
    }

    void optimiseLoadsPagmoOnlyInItsModule()
    {
        Folder f;
        const QStringList objects =
            loadedObjects(GAITSYM_BINARY,
                          {"optimise", "-c", "ball.xml", "--genome", "start.txt", "--algorithm",
                           "de", "--output-dir", "run", "--generations", "1", "--jobs", "1"},
                          f.dir.path());
        QVERIFY2(mapsAny(objects, {"libgaitsym-optimise.so"}) && mapsAny(objects, {"libpagmo"}),
                 qPrintable(objects.join(' ')));
        QVERIFY(!mapsAny(objects, {"libOSMesa", "libQt6Gui", "libmpi"}));
    }
};

GAITSYM_REGISTER_TEST(TestOptimise)
#include "tst_optimise.moc"
