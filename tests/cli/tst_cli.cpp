// SPDX-License-Identifier: GPL-3.0-or-later
// The gaitsym command line, driven as a user's script would drive it: exit codes, messages,
// output files and GaitSym 2014's options.
#include <QCoreApplication>
#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <csignal>
#include <sys/types.h>
#include <cstring>

#include "CliTestSupport.h"
#include "TestRegistry.h"

using namespace clitest;

class TestCli : public QObject {
    Q_OBJECT

private slots:
    void malformedCorpusIsRejectedWithLocatedErrors_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("expected");
        QFile table(GAITSYM_MALFORMED_DIR "/EXPECTED.tsv");
        QVERIFY(table.open(QIODevice::ReadOnly));
        int rows = 0;
        for (const QByteArray &raw : table.readAll().split('\n')) {
            const QString line = QString::fromUtf8(raw);
            if (line.trimmed().isEmpty() || line.startsWith('#'))
                continue;
            const QStringList f = line.split('\t');
            QCOMPARE(f.size(), 3);
            QTest::newRow(qPrintable(f[0])) << f[0] << f[1].toInt() << f[2];
            ++rows;
        }
        QVERIFY(rows >= 40);
    }

    void malformedCorpusIsRejectedWithLocatedErrors()
    {
        QFETCH(QString, file);
        QFETCH(int, line);
        QFETCH(QString, expected);
        const QString path = QString(GAITSYM_MALFORMED_DIR "/") + file;
        for (const QString &mode : {QString("--check"), QString()}) {
            QStringList args{"-c", path};
            if (!mode.isEmpty())
                args.prepend(mode);
            const Run r = runGaitsym(args);
            QVERIFY2(!r.crashed, "gaitsym crashed or hung");
            QCOMPARE(r.exitCode, 1);
            const QString where = line > 0 ? QString("%1:%2:").arg(path).arg(line) : path + ":";
            QVERIFY2(r.err.contains(where) && r.err.contains("error"), qPrintable(r.err));
            QVERIFY2(r.err.contains(expected), qPrintable(r.err));
        }
    }

    void hugeAndTruncatedFilesAreRefused()
    {
        QTemporaryDir dir;
        // A 50 MB model cut in the middle of an element.
        {
            QFile f(dir.filePath("truncated.xml"));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("<?xml version=\"1.0\"?>\n<GAITSYMODE>\n");
            const QByteArray body = "<BODY ID=\"B%1\" Mass=\"1\" MOI=\"0.1 0.1 0.1 0 0 0\" "
                                    "Position=\"0 0 1\" Quaternion=\"1 0 0 0\" "
                                    "LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n";
            int lines = 2;
            for (int i = 0; f.size() < 50 * 1000 * 1000; ++i, ++lines)
                f.write(QString::fromUtf8(body).arg(i).toUtf8());
            f.write("<BODY ID=\"Cut\" Mass=\"1\" MOI=\"0.1 0.1");
            f.close();
            // Reading 50 MB takes over a minute in the sanitizer build: a generous time-out.
            const Run r = runGaitsym({"--check", "-c", f.fileName()}, QString(), 600000);
            QVERIFY(!r.crashed);
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains(QString("%1:%2:").arg(f.fileName()).arg(lines + 1)),
                     qPrintable(r.err.left(500)));
        }
        // A file over the 256 MiB limit, and the option that raises the limit.
        {
            QFile f(dir.filePath("huge.xml"));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("<?xml version=\"1.0\"?>\n<GAITSYMODE>\n");
            const QByteArray chunk(4 << 20, ' ');
            while (f.size() <= (256LL << 20))
                f.write(chunk);
            f.close();
            const Run r = runGaitsym({"--check", "-c", f.fileName()});
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains("over the limit of 268435456 bytes"), qPrintable(r.err));
            QVERIFY(r.err.contains("--max-file-size"));
            QFile::remove(f.fileName());
        }
    }

    void lengthLimitsAreLocatedErrorsAndOptionsRaiseThem()
    {
        QTemporaryDir dir;
        // An ID of 300 bytes: refused by default, read with --max-id-length 300.
        const QString id(300, 'b');
        const QString model = writeModel(
            dir, QString(),
            QString(
                R"xml(<BODY ID="%1" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 2" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>)xml")
                .arg(id));
        const Run refused = runGaitsym({"--check", "-c", model});
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains(model + ":10:7: error: BODY \"" + id.left(32) +
                                      "...\" attribute ID: the ID is 300 bytes long, over the "
                                      "limit of 256 bytes (raise it with --max-id-length)"),
                 qPrintable(refused.err));
        QCOMPARE(runGaitsym({"--check", "--max-id-length", "300", "-c", model}).exitCode, 0);
        // Names: GLOBAL's attribute IntegrationStepSize is 19 bytes long.
        const Run names = runGaitsym({"--check", "--max-name-length", "18", "-c", model});
        QCOMPARE(names.exitCode, 1);
        QVERIFY2(names.err.contains(model + ":4:") &&
                     names.err.contains("the attribute name is 19 bytes long, over the limit of 18 "
                                        "bytes (raise it with --max-name-length)"),
                 qPrintable(names.err));
        // Values: IOCONTROL's OldStyleInputs="false" is the first value longer than 4 bytes.
        const Run values =
            runGaitsym({"--check", "--max-value-length", "4", "--max-id-length", "300", "-c", model});
        QCOMPARE(values.exitCode, 1);
        QVERIFY2(values.err.contains(model +
                                     ":3:12: error: IOCONTROL attribute OldStyleInputs: the "
                                     "value is 5 bytes long, over the limit of 4 bytes "
                                     "(raise it with --max-value-length)"),
                 qPrintable(values.err));
        for (const char *option :
             {"--max-name-length", "--max-id-length", "--max-value-length", "--max-mesh-size",
              "--max-mesh-vertices", "--max-mesh-triangles"}) {
            const Run bad = runGaitsym({option, "0"});
            QCOMPARE(bad.exitCode, 1);
            QVERIFY(bad.err.contains(QString(option) + " needs a positive whole number"));
        }
        // The default value limit, 64 MiB, with a value one byte longer.
        {
            QFile f(dir.filePath("long_value.xml"));
            QVERIFY(f.open(QIODevice::WriteOnly));
            QString text = QString::fromUtf8(kModel);
            text.replace("%GLOBAL%", QString()).replace("%EXTRA%", QString());
            text.replace("<BODY ID=\"Bob\"", "<BODY ID=\"Bob\" Note=\"%NOTE%\"");
            const QByteArray bytes = text.toUtf8();
            const qsizetype at = bytes.indexOf("%NOTE%");
            f.write(bytes.left(at));
            f.write(QByteArray((64 << 20) + 1, 'x'));
            f.write(bytes.mid(at + 6));
            f.close();
            const Run r = runGaitsym({"--check", "-c", f.fileName()});
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains(f.fileName() + ":7:") &&
                         r.err.contains("BODY \"Bob\" attribute Note: the value is 67108865 bytes "
                                        "long, over the limit of 67108864 bytes"),
                     qPrintable(r.err.left(1000)));
            const Run raised =
                runGaitsym({"--check", "--max-value-length", "67108865", "-c", f.fileName()});
            QCOMPARE(raised.exitCode, 0); // Note is only an unknown attribute
            QFile::remove(f.fileName());
        }
    }

    void meshLimitsAreSetFromTheCommandLine()
    {
        // A unit cube (8 vertices, 12 triangles) gives a body its mass with Density.
        QTemporaryDir dir;
        {
            QFile obj(dir.filePath("cube.obj"));
            QVERIFY(obj.open(QIODevice::WriteOnly));
            for (int i = 0; i < 8; ++i)
                obj.write(QString("v %1 %2 %3\n")
                              .arg(i & 1)
                              .arg((i >> 1) & 1)
                              .arg((i >> 2) & 1)
                              .toUtf8());
            obj.write("f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\nf 3 7 4\nf 4 7 8\n"
                      "f 1 5 3\nf 3 5 7\nf 2 4 6\nf 4 8 6\n");
        }
        const QString model = writeModel(
            dir, QString(),
            R"xml(<BODY ID="Cube" GraphicFile="cube.obj" Density="1000" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>)xml");
        QCOMPARE(runGaitsym({"--check", "-c", model}).exitCode, 0);
        const Run triangles = runGaitsym({"--check", "--max-mesh-triangles", "11", "-c", model});
        QCOMPARE(triangles.exitCode, 1);
        QVERIFY2(triangles.err.contains(model + ":10:") &&
                     triangles.err.contains("BODY \"Cube\" attribute GraphicFile") &&
                     triangles.err.contains("more than the mesh limits of 10000000 vertices and "
                                            "11 triangles"),
                 qPrintable(triangles.err));
        const Run vertices = runGaitsym({"--check", "--max-mesh-vertices", "7", "-c", model});
        QCOMPARE(vertices.exitCode, 1);
        QVERIFY2(vertices.err.contains("more than the mesh limits of 7 vertices"),
                 qPrintable(vertices.err));
        const Run size = runGaitsym({"--check", "--max-mesh-size", "10", "-c", model});
        QCOMPARE(size.exitCode, 1);
        QVERIFY2(size.err.contains("more than the mesh file limit of 10"), qPrintable(size.err));
        QCOMPARE(runGaitsym({"--check", "--max-mesh-triangles", "12", "--max-mesh-vertices", "8", "-c",
                          model})
                     .exitCode,
                 0);
    }

    void helpAndVersionExitZero()
    {
        const Run help = runGaitsym({"--help"});
        QCOMPARE(help.exitCode, 0);
        QVERIFY(help.out.contains("--outputName"));
        QVERIFY(help.out.contains("XMLDebug"));
        const Run version = runGaitsym({"--version"});
        QCOMPARE(version.exitCode, 0);
        QVERIFY(version.out.contains("ODE"));
    }

    void badOptionsAreRefusedWithAReason()
    {
        QCOMPARE(runGaitsym({"--no-such-option"}).exitCode, 1);
        const Run genome = runGaitsym({"-m", "template.xml"});
        QCOMPARE(genome.exitCode, 1);
        QVERIFY(genome.err.contains("give the genome file with -c GENOME"));
        const Run missing = runGaitsym({"-c"});
        QCOMPARE(missing.exitCode, 1);
        QVERIFY(missing.err.contains("-c needs a model file name"));
        QCOMPARE(runGaitsym({"-c", "/nonexistent/model.xml"}).exitCode, 1);
        const Run dir = runGaitsym({"-c", QDir::tempPath()});
        QCOMPARE(dir.exitCode, 1);
        QVERIFY(dir.err.contains("directory"));
    }

    void scoreFileHoldsOneLittleEndianDouble()
    {
        QTemporaryDir dir;
        const QString model = writeModel(dir);
        const Run r = runGaitsym({"-c", model, "-s", "score.bin"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        const QString summary = lastSummaryLine(r.err);
        QVERIFY2(summary.startsWith("Simulation Time:"), qPrintable(r.err));
        QFile f(dir.filePath("score.bin"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bytes = f.readAll();
        QCOMPARE(bytes.size(), 8);
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i)
            bits |= std::uint64_t(static_cast<unsigned char>(bytes[i])) << (8 * i);
        double score;
        std::memcpy(&score, &bits, 8);
        // The slider moves Bob at 1 m/s along X: its final X after n steps of 1 ms.
        const int n = stepsToPass(0.5, 1e-3);
        QCOMPARE(summaryValue(summary, "Steps:"), double(n));
        QVERIFY(std::abs(score - n * 1e-3) < 1e-9);
        QCOMPARE(score, summaryValue(summary, "Score:"));
        // BMR 2 W over the run.
        QVERIFY(std::abs(summaryValue(summary, "Energy:") - 0) < 1e-12); // mechanical
        QVERIFY(std::abs(summary.section("Metabolic Energy: ", 1).section(' ', 0, 0).toDouble() -
                         2 * n * 1e-3) < 1e-9);
        QVERIFY(summary.contains("End: time limit"));
    }

    void simulationTimeLimitOverridesGlobal()
    {
        QTemporaryDir dir;
        const Run r = runGaitsym({"-c", writeModel(dir), "-ST", "0.1"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(summaryValue(lastSummaryLine(r.err), "Steps:"), double(stepsToPass(0.1, 1e-3)));
    }

    void sharedIdsDumpInLookupOrder()
    {
        QTemporaryDir dir;
        const Run r = runGaitsym({"-c", writeModel(dir), "-on", "Bob"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.contains("also used by a BODY"), qPrintable(r.err));
        QFile body(dir.filePath("Bob.dump")), joint(dir.filePath("Bob.JOINT.dump"));
        QVERIFY(body.open(QIODevice::ReadOnly));
        QVERIFY(joint.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = body.readAll().split('\n');
        QVERIFY(rows[0].startsWith("Time\tXP\tYP\tZP\tXV"));
        QCOMPARE(rows.size(), stepsToPass(0.5, 1e-3) + 2); // header, rows, final newline
        QVERIFY(rows[1].startsWith("0.001\t0.001\t"));
        QVERIFY(joint.readLine().startsWith("Time\tXA\tYA\tZA\tDistance"));
    }

    void outputDirectoryCollectsTheFiles()
    {
        QTemporaryDir dir;
        const Run r = runGaitsym({"-c", writeModel(dir), "-on", "Bob", "-s", "score.bin",
                               "--output-dir", "out", "-t", "0.25", "-M", "state.xml"},
                              dir.path());
        QCOMPARE(r.exitCode, 0);
        for (const char *f : {"out/Bob.dump", "out/score.bin", "out/state.xml"})
            QVERIFY2(QFile::exists(dir.filePath(f)), f);
    }

    void globalOutputTimeOverridesTheCommandLineButTheUsersFileNameWins()
    {
        // GaitSym 2014 let GLOBAL win over -M and -t; here GLOBAL's time still wins, but the
        // user's own file name is used (docs/compatibility.md).
        QTemporaryDir dir;
        const QString model = writeModel(
            dir, "OutputModelStateFilename=\"fromfile.xml\" OutputModelStateAtTime=\"0.1\"");
        const Run r = runGaitsym({"-c", model, "-M", "fromcli.xml", "-t", "0.3"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        QVERIFY(!QFile::exists(dir.filePath("fromfile.xml")));
        QFile state(dir.filePath("fromcli.xml"));
        QVERIFY(state.open(QIODevice::ReadOnly));
        const QRegularExpression time("SimulationTime=\"([^\"]+)\"");
        const auto m = time.match(QString::fromUtf8(state.readAll()));
        QVERIFY(m.hasMatch());
        QVERIFY2(std::abs(m.captured(1).toDouble() - 0.1) < 0.002, qPrintable(m.captured(1)));
        // The state reloads, and from it a further run does not write again at once.
        const Run again = runGaitsym({"--check", "-c", dir.filePath("fromcli.xml")}, dir.path());
        QCOMPARE(again.exitCode, 0);
    }

    void checkReportsWithoutRunningAndStrictPromotesWarnings()
    {
        QTemporaryDir dir;
        const QString model = writeModel(dir, QString(), "<WIDGET/>");
        const Run check = runGaitsym({"--check", "-c", model}, dir.path());
        QCOMPARE(check.exitCode, 0);
        QVERIFY(check.out.contains("OK"));
        QVERIFY(!check.err.contains("Simulation Time:"));
        const Run strict = runGaitsym({"--check", "--strict", "-c", model}, dir.path());
        QCOMPARE(strict.exitCode, 1);
        QVERIFY(strict.err.contains(":10:1: error: WIDGET: unknown element"));
    }

    void ignoredOptionsWarn()
    {
        QTemporaryDir dir;
        const Run r = runGaitsym({"-c", writeModel(dir), "-w", "640", "480", "-O"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.err.contains("-w is the window size of GaitSym 2014's GLUT viewer"));
        QVERIFY(r.err.contains("-O had no effect"));
        // Camera options place the pictures' camera; with no pictures asked for they say so.
        const Run camera = runGaitsym({"-c", writeModel(dir), "-f", "5", "-W", "640", "480"},
                                   dir.path());
        QCOMPARE(camera.exitCode, 0);
        QVERIFY(camera.err.contains("-W places the camera of --frames, --snapshot and --movie"));
    }

    void abortsExitZeroWithTheirReason()
    {
        QTemporaryDir dir;
        const QString model = writeModel(dir, QString(), QString());
        QString text;
        {
            QFile f(model);
            QVERIFY(f.open(QIODevice::ReadOnly));
            text = QString::fromUtf8(f.readAll());
        }
        text.replace("AngularVelocity=\"0 0 0\"/>",
                     "AngularVelocity=\"0 0 0\" PositionHighBound=\"0.2005 10 10\"/>");
        QFile f(model);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(text.toUtf8());
        f.close();
        const Run r = runGaitsym({"-c", model, "-s", "s.bin"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.contains("Failed due to position error 1 in: Bob"), qPrintable(r.err));
        // X passes 0.2005 during the step to t = 0.201 s.
        QCOMPARE(summaryValue(lastSummaryLine(r.err), "Steps:"), 201.0);
        QVERIFY(QFile::exists(dir.filePath("s.bin")));
    }

    // --frames on the example: one frame every 1/fps of simulated time from t = 0 to the
    // time limit (3 s at 5 fps: 16 frames), each a PNG of the asked size with the model in it.
    void framesOfTheExampleModel()
    {
        QTemporaryDir dir;
        const Run r = runGaitsym(
            {"--frames", "out", "--fps", "5", "--size", "320x240", "--body-colour", "00ff00"},
            dir.path());
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.contains("wrote 16 frames to out"), qPrintable(r.err));
        const QStringList files = QDir(dir.filePath("out")).entryList({"*.png"}, QDir::Files);
        QCOMPARE(files.size(), 16);
        QCOMPARE(files.first(), QString("frame000000.png"));
        QCOMPARE(files.last(), QString("frame000015.png"));
        for (const QString &file : files) {
            const QImage image(dir.filePath("out/" + file), "PNG");
            QVERIFY2(!image.isNull(), qPrintable(file));
            QCOMPARE(image.size(), QSize(320, 240));
            // Not blank: the blue sky, the floor, and the bodies in --body-colour's green.
            int green = 0, sky = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QRgb p = image.pixel(x, y);
                    green += qGreen(p) > qRed(p) + 60 && qGreen(p) > qBlue(p) + 60;
                    sky += qBlue(p) > qRed(p) + 10 && qBlue(p) > qGreen(p);
                }
            QVERIFY2(green > 200 && sky > 1000, qPrintable(file));
        }
        // The hopper leaves the ground: its frames are not all the same picture.
        QVERIFY(QImage(dir.filePath("out/frame000000.png")) !=
                QImage(dir.filePath("out/frame000007.png")));
        QVERIFY(QDir(dir.filePath("out")).entryList(QDir::Hidden | QDir::Files).size() == 16);
    }

    void snapshotAndCameraOptions()
    {
        QTemporaryDir dir;
        const Run r = runGaitsym({"-c", writeModel(dir), "--snapshot", "0.25", "mid.png",
                               "--snapshot", "9", "late.png", "-W", "200", "100", "-f", "20",
                               "-D", "4", "--azimuth", "30", "--elevation", "10", "--track",
                               "full"},
                              dir.path());
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(QImage(dir.filePath("mid.png")).size(), QSize(200, 100));
        // A time after the end of the run: the end is drawn, with a warning.
        QVERIFY(r.err.contains("before the snapshot time 9 s; late.png shows the end of the run"));
        QCOMPARE(QImage(dir.filePath("late.png")).size(), QSize(200, 100));
    }

    // Picture problems found before the run: a frames folder that cannot be made, an unusable
    // size; a mesh that cannot be found is a located warning and a box.
    void pictureProblems()
    {
        QTemporaryDir dir;
        QFile blocker(dir.filePath("file"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        const Run folder = runGaitsym({"-c", writeModel(dir), "--frames", "file/frames"}, dir.path());
        QCOMPARE(folder.exitCode, 1);
        QVERIFY2(folder.err.contains("error: cannot create the folder file/frames"),
                 qPrintable(folder.err));
        QVERIFY(!folder.err.contains("Simulation Time:"));
        for (const QStringList &bad : {QStringList{"--size", "12"}, QStringList{"--fps", "0"},
                                       QStringList{"-W", "640"}, QStringList{"--track", "y"}}) {
            const Run r = runGaitsym(QStringList{"-c", writeModel(dir)} + bad, dir.path());
            QCOMPARE(r.exitCode, 1);
            QVERIFY(r.err.contains("error: " + bad[0]));
        }
        const QString model = writeModel(dir, QString(), QString(), "meshless.xml");
        QFile f(model);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QByteArray text = f.readAll();
        text.replace("LinearVelocity=\"1 0 0\"", "LinearVelocity=\"1 0 0\" GraphicFile=\"gone.obj\"");
        f.resize(0);
        f.write(text);
        f.close();
        const Run r = runGaitsym({"-c", model, "--snapshot", "0", "start.png"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.contains("meshless.xml:7:1: warning: BODY \"Bob\" attribute GraphicFile: "
                                "cannot find the mesh file \"gone.obj\""),
                 qPrintable(r.err));
        QVERIFY(!QImage(dir.filePath("start.png")).isNull());
    }

    // --movie streams to ffmpeg when it is installed and says how to get it when it is not.
    void movieNeedsFfmpeg()
    {
        QTemporaryDir dir;
        const Run r = runGaitsym({"-c", writeModel(dir), "--movie", "run.mp4", "--size", "160x120",
                               "--fps", "10"},
                              dir.path());
        if (QStandardPaths::findExecutable("ffmpeg").isEmpty()) {
            QCOMPARE(r.exitCode, 1);
            QVERIFY(r.err.contains("--movie: making a movie needs ffmpeg, which is not installed"));
            QVERIFY(r.err.contains("apt-get install ffmpeg"));
            QVERIFY(!QFile::exists(dir.filePath("run.mp4")));
        } else {
            QCOMPARE(r.exitCode, 0);
            QVERIFY(QFileInfo(dir.filePath("run.mp4")).size() > 0);
            QVERIFY(!QFile::exists(dir.filePath("run.partial.mp4")));
        }
    }

    void bundledExampleRunsByDefault()
    {
        const Run r = runGaitsym({"-q"});
        QCOMPARE(r.exitCode, 0);
        QTemporaryDir dir;
        const Run loud = runGaitsym({"-s", "score.bin"}, dir.path());
        QCOMPARE(loud.exitCode, 0);
        QVERIFY(loud.err.contains("bundled example"));
        const QString summary = lastSummaryLine(loud.err);
        QVERIFY(summary.startsWith("Simulation Time:"));
        const double expected = QString(GAITSYM_HOPPER_SCORE).toDouble();
        QVERIFY2(std::abs(summaryValue(summary, "Score:") - expected) <= 1e-9 * std::abs(expected) + 1e-12,
                 qPrintable(summary));
    }

    void kinematicsFileRoundTripsThroughTheCommandLine()
    {
        QTemporaryDir dir;
        const QString model = writeModel(dir);
        const Run record = runGaitsym({"-c", model, "-K", "k.tsv", "-S", "2", "-on", "Bob"}, dir.path());
        QCOMPARE(record.exitCode, 0);
        QFile k(dir.filePath("k.tsv"));
        QVERIFY(k.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = k.readAll().split('\n');
        QCOMPARE(rows[0], QByteArray("time\tBob_X\tBob_Y\tBob_Z\tBob_Q0\tBob_Q1\tBob_Q2\tBob_Q3\t"));
        // A row before every second step, the first at t = 0.
        QVERIFY(rows[1].startsWith("0\t0\t0\t1\t1\t0\t0\t0\t"));
        QVERIFY(rows[2].startsWith("0.002\t"));
        QCOMPARE(rows.size(), (stepsToPass(0.5, 1e-3) + 1) / 2 + 2);
        QFile::rename(dir.filePath("Bob.dump"), dir.filePath("original.dump"));
        // Replaying it ends at the end of the file, normally.
        const Run replay = runGaitsym({"-c", model, "-J", "k.tsv", "-on", "Bob"}, dir.path());
        QCOMPARE(replay.exitCode, 0);
        QVERIFY2(lastSummaryLine(replay.err).contains("End: end of the kinematics file"),
                 qPrintable(replay.err));
        // A broken kinematics file is refused before the run.
        QFile bad(dir.filePath("bad.tsv"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(rows[0] + "\n0\t1\t2\n");
        bad.close();
        const Run refused = runGaitsym({"-c", model, "-J", "bad.tsv"}, dir.path());
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains("bad.tsv:2:1: error: expected 8 numbers, found 3"),
                 qPrintable(refused.err));
    }

    void summaryTracesTheRun()
    {
        QTemporaryDir dir;
        const QString model = writeModel(dir);
        const Run r = runGaitsym({"-c", model, "--summary", "run.json"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        QFile f(dir.filePath("run.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray json = f.readAll();
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        const QJsonObject o = doc.object();
        for (const char *key : {"program_version", "ode_version", "model_path", "model_sha256",
                                "command_line", "genome", "score", "end_reason", "sim_time",
                                "steps", "mechanical_energy", "metabolic_energy", "targets",
                                "corrections"})
            QVERIFY2(o.contains(key), key);
        QVERIFY(o["genome"].isNull());
        QCOMPARE(o["steps"].toInt(), stepsToPass(0.5, 1e-3));
        QCOMPARE(o["end_reason"].toString(), QString("time limit"));
        QCOMPARE(o["score"].toDouble(), summaryValue(lastSummaryLine(r.err), "Score:"));
        QFile m(model);
        QVERIFY(m.open(QIODevice::ReadOnly));
        QCOMPARE(o["model_sha256"].toString(),
                 QString(QCryptographicHash::hash(m.readAll(), QCryptographicHash::Sha256).toHex()));
        QVERIFY(o["targets"].isArray());
    }

    void numericalFailureEndsTheRunCleanly_data()
    {
        QTest::addColumn<QString>("global");
        QTest::addColumn<QString>("extra");
        QTest::addColumn<QString>("element");
        QTest::addColumn<int>("steps");
        // A huge muscle force: tensions that are not finite are caught before the world step,
        // on the first step, and the muscle is named.
        QTest::newRow("huge DampedSpring force")
            << QString()
            << QString(
                   R"xml(<MUSCLE ID="Huge" Type="DampedSpring" Strap="TwoPoint" OriginBodyID="World" Origin="World -1 0 1" InsertionBodyID="Bob" Insertion="Bob 0 0 0" UnloadedLength="0.5" SpringConstant="1e300" Area="1e10" Damping="0"/>
<DRIVER ID="On" Type="Fixed" TargetID="Huge" Value="1"/>)xml")
            << "MUSCLE Huge" << 1;
        QTest::newRow("huge MinettiAlexander force")
            << QString()
            << QString(
                   R"xml(<MUSCLE ID="Huge" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="World" Origin="World -1 0 1" InsertionBodyID="Bob" Insertion="Bob 0 0 0" PCA="1e300" FibreLength="0.5" ForcePerUnitArea="1e300" VMaxFactor="8" ActivationK="0.17"/>
<DRIVER ID="On" Type="Fixed" TargetID="Huge" Value="1"/>)xml")
            << "MUSCLE Huge" << 1;
        // A spring far too stiff for its step size: the one-step tension lag makes each swing
        // larger until the tension is no longer finite.
        QTest::newRow("diverging stiff spring")
            << QString()
            << QString(
                   R"xml(<MUSCLE ID="Spring" Type="DampedSpring" Strap="TwoPoint" OriginBodyID="World" Origin="World -1 0 1" InsertionBodyID="Bob" Insertion="Bob 0 0 0" UnloadedLength="0.5" SpringConstant="1e9" Area="1" Damping="0"/>
<DRIVER ID="On" Type="Fixed" TargetID="Spring" Value="1"/>)xml")
            << "MUSCLE Spring" << -1;
        // An unstable world: with CFM 0 the slider and a hinge on the same body over-constrain
        // it, ODE's system is singular and its step fails (with CFM 1e-10 the same model runs).
        QTest::newRow("CFM 0 with redundant joints")
            << QString("CFM=\"0\" ERP=\"1\"")
            << QString(
                   R"xml(<JOINT ID="Pin" Type="Hinge" Body1ID="Bob" Body2ID="World" HingeAnchor="World 0 0 1" HingeAxis="World 0 1 0"/>)xml")
            << "ODE" << 1;
    }

    void numericalFailureEndsTheRunCleanly()
    {
        // The run ends with the reason, the time and the element, the normal exit code, the end
        // line and a finite score and energies; ODE never aborts the process.
        QFETCH(QString, global);
        QFETCH(QString, extra);
        QFETCH(QString, element);
        QFETCH(int, steps);
        QTemporaryDir dir;
        QString model = writeModel(dir, QString(), extra);
        if (!global.isEmpty()) {
            QFile f(model);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QString text = QString::fromUtf8(f.readAll());
            text.replace("ERP=\"0.2\" CFM=\"1e-10\"", global);
            f.resize(0);
            f.write(text.toUtf8());
        }
        const Run r = runGaitsym({"-c", model, "-s", "score.bin", "--summary", "s.json"}, dir.path());
        QVERIFY2(!r.crashed, qPrintable(r.err));
        QCOMPARE(r.exitCode, 0);
        const QString summary = lastSummaryLine(r.err);
        QVERIFY2(!summary.isEmpty(), qPrintable(r.err));
        const NumericalFailure failure = numericalFailure(summary);
        QVERIFY2(failure.element == element, qPrintable(summary));
        // The reason line comes first, then the end line; both give the time of the last step.
        QCOMPARE(failure.time, summaryValue(summary, "Time:"));
        if (steps > 0)
            QCOMPARE(summaryValue(summary, "Steps:"), double(steps));
        QVERIFY(summaryValue(summary, "Steps:") < stepsToPass(0.5, 1e-3));
        QVERIFY2(r.err.contains("\nnumerical failure at t = ") ||
                     r.err.startsWith("numerical failure at t = "),
                 qPrintable(r.err));
        QVERIFY(!r.err.contains("Aborted") && !r.err.contains("ODE INTERNAL ERROR"));
        QVERIFY(std::isfinite(summaryValue(summary, "Score:")));
        QVERIFY2(std::isfinite(summaryValue(summary, "Energy:")), qPrintable(summary));
        const double metabolic =
            summary.section("Metabolic Energy: ", 1).section(' ', 0, 0).toDouble();
        QVERIFY2(std::isfinite(metabolic), qPrintable(summary));
        QFile f(dir.filePath("s.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        QVERIFY(o["numerical_failure"].toBool());
        QVERIFY(o["end_reason"].toString().contains(" in " + element));
        QVERIFY(QFile::exists(dir.filePath("score.bin")));
    }

    void interruptLeavesCompleteDumpsAndNoScore()
    {
        QTemporaryDir dir;
        const QString model = writeModel(dir);
        // A run long enough to be interrupted: 100 s at 1 µs steps.
        {
            QFile f(model);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QString text = QString::fromUtf8(f.readAll());
            text.replace("IntegrationStepSize=\"1e-3\"", "IntegrationStepSize=\"1e-6\"");
            text.replace("TimeLimit=\"0.5\"", "TimeLimit=\"100\"");
            f.resize(0);
            f.write(text.toUtf8());
        }
        for (const auto &[signal, code] : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}}) {
            QProcess p;
            p.setWorkingDirectory(dir.path());
            p.start(GAITSYM_BINARY, {"-c", model, "-on", "Bob", "-s", "score.bin"});
            QVERIFY(p.waitForStarted());
            QTest::qWait(1500);
            ::kill(pid_t(p.processId()), signal);
            QVERIFY(p.waitForFinished(30000));
            QCOMPARE(p.exitCode(), code);
            const QString err = QString::fromUtf8(p.readAllStandardError());
            QVERIFY2(lastSummaryLine(err).contains("End: interrupted"), qPrintable(err));
            QVERIFY(!QFile::exists(dir.filePath("score.bin")));
            // Every dump line is whole: the same number of columns as the header.
            for (const char *name : {"Bob.dump", "Bob.JOINT.dump"}) {
                QFile d(dir.filePath(name));
                QVERIFY(d.open(QIODevice::ReadOnly));
                const QByteArray all = d.readAll();
                QVERIFY(all.endsWith('\n'));
                const QList<QByteArray> lines = all.split('\n');
                const qsizetype columns = lines[0].count('\t');
                QVERIFY(lines.size() > 10);
                for (qsizetype i = 1; i + 1 < lines.size(); ++i)
                    QCOMPARE(lines[i].count('\t'), columns);
            }
        }
    }

    void bundledHopperLeavesTheGroundThreeTimes()
    {
        // The default example: eight muscles on cyclic drivers make it hop on flat ground. Both
        // feet (spheres of radius 0.1) are off the ground when their centres are above 0.101 m.
        QTemporaryDir dir;
        const Run r = runGaitsym({"-on", "LeftFoot", "-on", "RightFoot", "-on", "Pelvis"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        QVERIFY(lastSummaryLine(r.err).contains("End: time limit"));
        QFile left(dir.filePath("LeftFoot.dump")), right(dir.filePath("RightFoot.dump"));
        QVERIFY(left.open(QIODevice::ReadOnly) && right.open(QIODevice::ReadOnly));
        left.readLine();
        right.readLine();
        int flights = 0;
        bool flying = false;
        while (!left.atEnd() && !right.atEnd()) {
            const double zl = left.readLine().split('\t')[3].toDouble();
            const double zr = right.readLine().split('\t')[3].toDouble();
            const bool off = zl > 0.101 && zr > 0.101;
            flights += off && !flying;
            flying = off;
        }
        QVERIFY2(flights >= 3, qPrintable(QString::number(flights)));
        QFile pelvis(dir.filePath("Pelvis.dump"));
        QVERIFY(pelvis.open(QIODevice::ReadOnly));
        pelvis.readLine();
        double minZ = 1e9;
        while (!pelvis.atEnd())
            minZ = std::min(minZ, pelvis.readLine().split('\t')[3].toDouble());
        QVERIFY(minZ > 0.6); // it lands on its feet and never falls
    }

    void chimpanzeeEndsWhereGaitSym2014Ends_data()
    {
        QTest::addColumn<QStringList>("options");
        QTest::addColumn<double>("score");
        QTest::addColumn<double>("scoreTolerance");
        QTest::addColumn<double>("mechanical");
        QTest::addColumn<double>("metabolic");
        QTest::addColumn<double>("energyTolerance");
        // GaitSym 2014: score 0.325244, mechanical energy -30.2899 J, metabolic 51.4577 J. Its
        // own code relinked against ODE 0.16 gives 0.32524, so a faithful run lands within 1e-4.
        QTest::newRow("gaitsym2014") << QStringList() << 0.325244 << 1e-4 << -30.2899 << 51.4577
                                     << 2e-4;
        // Every correction (the wrap reaction is the one this model uses): the numbers this
        // version gave before the default became GaitSym 2014's.
        QTest::newRow("corrected") << QStringList{"--corrections", "all"} << 0.325111 << 1e-5
                                   << -30.4630 << 51.4831 << 1e-5;
    }

    void chimpanzeeEndsWhereGaitSym2014Ends()
    {
        // 13 bodies, 102 muscles on TwoPoint, NPoint and CylinderWrap straps, 12 cyclic drivers.
        QFETCH(QStringList, options);
        QFETCH(double, score);
        QFETCH(double, scoreTolerance);
        QFETCH(double, mechanical);
        QFETCH(double, metabolic);
        QFETCH(double, energyTolerance);
        const QString model = GAITSYM_SHARED_DIR "/models/chimpanzee/model.xml";
        if (!QFile::exists(model))
            QSKIP("the shared chimpanzee model is not present");
        QTemporaryDir dir;
        const Run r = runGaitsym(QStringList{"-c", model} + options, dir.path());
        QCOMPARE(r.exitCode, 0);
        const QString summary = lastSummaryLine(r.err);
        QCOMPARE(summaryValue(summary, "Steps:"), 10001.0);
        auto near = [](double value, double expected, double relative) {
            return std::abs(value - expected) <= relative * std::abs(expected);
        };
        QVERIFY2(near(summaryValue(summary, "Score:"), score, scoreTolerance), qPrintable(summary));
        const double metabolicEnergy =
            summary.section("Metabolic Energy: ", 1).section(' ', 0, 0).toDouble();
        QVERIFY2(near(metabolicEnergy, metabolic, energyTolerance), qPrintable(summary));
        QVERIFY2(near(summaryValue(summary, "Energy:"), mechanical, energyTolerance),
                 qPrintable(summary));
        // One note for the 52 cylinder wraps in GaitSym 2014's mode, none corrected, and one
        // for the undriven muscles in both; --strict does not make notes errors.
        const Run strict = runGaitsym(QStringList{"--check", "--strict", "-c", model} + options);
        QCOMPARE(strict.exitCode, 0);
        QCOMPARE(strict.err.count(": note: "), options.isEmpty() ? 2 : 1);
        QCOMPARE(strict.err.count("[undriven-muscles]"), 1);
        QVERIFY2(strict.out.contains(options.isEmpty() ? "2 note(s); corrections: none"
                                                       : "1 note(s); corrections: mac-start-fibre, "),
                 qPrintable(strict.out));
    }

    void correctionsAreNamedInTheFileOrOnTheCommandLine()
    {
        QTemporaryDir dir;
        // Names in any case, separated by commas and/or spaces; --check shows the set in force.
        const QString model = writeModel(dir, "Corrections=\"UGM-Heat, pid-restart  wrap-reaction\"");
        const Run check = runGaitsym({"--check", "-c", model}, dir.path());
        QCOMPARE(check.exitCode, 0);
        QVERIFY2(check.out.contains("corrections: ugm-heat, pid-restart, wrap-reaction"),
                 qPrintable(check.out));
        // --corrections overrides the file; all is expanded to its names.
        const Run overridden = runGaitsym({"--check", "--corrections", "none", "-c", model}, dir.path());
        QVERIFY2(overridden.out.contains("corrections: none"), qPrintable(overridden.out));
        const Run all = runGaitsym({"--check", "--corrections", "all", "-c", model}, dir.path());
        QVERIFY2(all.out.contains("corrections: mac-start-fibre, mac-pmech-sign, mae-first-step, "
                                  "ugm-heat, pid-restart, pid-target-interpolated, wrap-reaction, "
                                  "mac-serial-strain, global-first"),
                 qPrintable(all.out));
        // An unknown name is a located error listing the known names; on the command line, an
        // error naming the option.
        const QString bad = writeModel(dir, "Corrections=\"wrap-reaction, wrap-reactions\"", "",
                                       "bad.xml");
        const Run refused = runGaitsym({"--check", "-c", bad}, dir.path());
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains("bad.xml:6:80: error: GLOBAL attribute Corrections: unknown "
                                      "correction \"wrap-reactions\": expected none, all or names "
                                      "from mac-start-fibre, mac-pmech-sign"),
                 qPrintable(refused.err));
        const Run badOption = runGaitsym({"--check", "--corrections", "pid", "-c", model}, dir.path());
        QCOMPARE(badOption.exitCode, 1);
        QVERIFY2(badOption.err.contains("--corrections: unknown correction \"pid\""),
                 qPrintable(badOption.err));
    }

    void correctionsInForceAreInTheSummaryAndTheModelState()
    {
        QTemporaryDir dir;
        const QString model = writeModel(dir, "Corrections=\"all\"");
        const Run r = runGaitsym({"-c", model, "--corrections", "pid-restart,ugm-heat", "--summary",
                               "run.json", "-t", "0.2", "-M", "state.xml"},
                              dir.path());
        QCOMPARE(r.exitCode, 0);
        QFile f(dir.filePath("run.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonArray names = QJsonDocument::fromJson(f.readAll()).object()["corrections"].toArray();
        QCOMPARE(names.size(), 2);
        QCOMPARE(names[0].toString(), QString("ugm-heat"));
        QCOMPARE(names[1].toString(), QString("pid-restart"));
        // The model state's GLOBAL names the set in force, so the override survives a reload.
        QFile state(dir.filePath("state.xml"));
        QVERIFY(state.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(state.readAll());
        QVERIFY2(text.contains("Corrections=\"ugm-heat pid-restart\""), qPrintable(text));
        const Run reloaded = runGaitsym({"--check", "-c", dir.filePath("state.xml")});
        QVERIFY2(reloaded.out.contains("corrections: ugm-heat, pid-restart"), qPrintable(reloaded.out));
        // None in force: the model state says so.
        const Run none = runGaitsym({"-c", model, "--corrections", "none", "-t", "0.2", "-M",
                                  "none.xml", "--summary", "none.json"},
                                 dir.path());
        QCOMPARE(none.exitCode, 0);
        QFile n(dir.filePath("none.xml"));
        QVERIFY(n.open(QIODevice::ReadOnly));
        QVERIFY(QString::fromUtf8(n.readAll()).contains("Corrections=\"none\""));
        QFile nj(dir.filePath("none.json"));
        QVERIFY(nj.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(nj.readAll()).object()["corrections"].toArray().size(), 0);
    }

    void bundledWalkerTakesAlternatingSteps()
    {
        // The passive walker on its 3 degree slope: a foot is down when its sphere (radius 0.1)
        // is within 1 mm of the plane 0.0523 x + 0.998631 z = 0.
        QTemporaryDir dir;
        const Run r = runGaitsym({"-c", GAITSYM_EXAMPLES_DIR "/walker.xml", "-on", "LeftFoot", "-on",
                               "RightFoot", "-on", "Pelvis"},
                              dir.path());
        QCOMPARE(r.exitCode, 0);
        const double expected = QString(GAITSYM_WALKER_SCORE).toDouble();
        QVERIFY(std::abs(summaryValue(lastSummaryLine(r.err), "Score:") - expected) <= 1e-9);
        struct Landing {
            double time;
            char foot;
        };
        std::vector<Landing> landings;
        for (const char *foot : {"LeftFoot", "RightFoot"}) {
            QFile f(dir.filePath(QString(foot) + ".dump"));
            QVERIFY(f.open(QIODevice::ReadOnly));
            f.readLine();
            bool down = true; // both feet start on or near the ground
            bool first = true;
            while (!f.atEnd()) {
                const QList<QByteArray> c = f.readLine().split('\t');
                const double h = 0.0523 * c[1].toDouble() + 0.998631 * c[3].toDouble() - 0.1;
                const bool nowDown = h < 1e-3;
                if (first) {
                    down = nowDown;
                    first = false;
                } else if (nowDown && !down) {
                    landings.push_back({c[0].toDouble(), foot[0]});
                }
                down = nowDown;
            }
        }
        std::sort(landings.begin(), landings.end(),
                  [](const Landing &a, const Landing &b) { return a.time < b.time; });
        QVERIFY2(landings.size() >= 4, qPrintable(QString::number(landings.size())));
        for (size_t i = 1; i < landings.size(); ++i) {
            QVERIFY(landings[i].foot != landings[i - 1].foot); // left, right, left, ...
            QVERIFY(landings[i].time - landings[i - 1].time > 0.5);
        }
        // The pelvis moves forward throughout and never falls.
        QFile pelvis(dir.filePath("Pelvis.dump"));
        QVERIFY(pelvis.open(QIODevice::ReadOnly));
        pelvis.readLine();
        double lastX = -1e9, minZ = 1e9;
        int rows = 0;
        while (!pelvis.atEnd()) {
            const QList<QByteArray> c = pelvis.readLine().split('\t');
            if (++rows % 100 == 0) {
                QVERIFY(c[1].toDouble() > lastX);
                lastX = c[1].toDouble();
            }
            minZ = std::min(minZ, c[3].toDouble());
        }
        QVERIFY(lastX > 3.0);
        QVERIFY(minZ > 0.6);
    }
};

GAITSYM_REGISTER_TEST(TestCli)
#include "tst_cli.moc"
