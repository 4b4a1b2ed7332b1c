// SPDX-License-Identifier: GPL-3.0-or-later
// The gaitsym process as a whole: a plain run loads only what simulation needs, drawing and mesh
// reading come from run-time modules (build tree and install tree), the plain model argument,
// the subcommand words, the JSON summary's sorted keys, and the progress line on a terminal.
#include "CliTestSupport.h"
#include "TestRegistry.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcessEnvironment>
#include <QRegularExpression>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace clitest;

namespace {

// MPI (libmpi, through libgaitsym-mpi.so) is loaded only by a batch that mpirun started;
// pagmo2 with TBB and Boost.Serialization (through libgaitsym-optimise.so) only by optimise.
const QStringList kHeavy = {"libOSMesa",
                            "libLLVM",
                            "libQt6Gui",
                            "libQt6DBus",
                            "libassimp",
                            "libmpi",
                            "libgaitsym-mpi",
                            "libpagmo",
                            "libtbb",
                            "libboost_serialization",
                            "libgaitsym-optimise"};

// A closed unit cube (12 triangles, outward winding) and a model whose body takes its mass
// properties from it at 1000 kg/m³: mass 1 kg.
void writeDensityModel(const QTemporaryDir &dir)
{
    QFile obj(dir.filePath("cube.obj"));
    obj.open(QIODevice::WriteOnly);
    obj.write("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
              "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
              "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
    obj.close();
    QString text = QString::fromUtf8(kModel);
    text.replace("%GLOBAL%", "").replace("%EXTRA%", "");
    text.replace(R"(<BODY ID="Bob" Mass="1" MOI="0.1 0.1 0.1 0 0 0")",
                 R"(<BODY ID="Bob" Mass="1" MOI="0.1 0.1 0.1 0 0 0" GraphicFile="cube.obj" Density="1000")");
    QFile model(dir.filePath("density.xml"));
    model.open(QIODevice::WriteOnly);
    model.write(text.toUtf8());
}

// gaitsym on a pseudo-terminal (stderr and stdout), everything it wrote, and its exit code.
struct TerminalRun {
    QByteArray output;
    int exitCode = -1;
};

TerminalRun runOnTerminal(const QStringList &arguments, const QString &workingDirectory)
{
    TerminalRun run;
    std::vector<std::string> args = {GAITSYM_BINARY};
    for (const QString &a : arguments)
        args.push_back(a.toStdString());
    std::vector<char *> argv;
    for (auto &a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string folder = workingDirectory.toStdString();
    int master = -1;
    const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
    if (pid < 0) {
        run.output = QByteArray("no pseudo-terminal: forkpty failed (") + std::strerror(errno) +
                     "); these tests need /dev/pts mounted";
        return run;
    }
    if (pid == 0) {
        if (chdir(folder.c_str()) != 0)
            _exit(127);
        execv(argv[0], argv.data());
        _exit(127);
    }
    const auto start = std::chrono::steady_clock::now();
    char buffer[4096];
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
        pollfd fd{master, POLLIN, 0};
        if (poll(&fd, 1, 200) > 0) {
            const ssize_t n = read(master, buffer, sizeof buffer);
            if (n <= 0)
                break; // EIO once the child has closed the terminal
            run.output.append(buffer, int(n));
        }
    }
    close(master);
    int status = 0;
    waitpid(pid, &status, 0);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

} // namespace

class TestProcess : public QObject {
    Q_OBJECT

private:
    // An install of this build in a temporary prefix (cmake --install), made once.
    QTemporaryDir m_prefix;
    bool m_installed = false;

    QString installedBinary()
    {
        if (!m_installed) {
            QProcess install;
            install.start(GAITSYM_CMAKE_COMMAND,
                          {"--install", GAITSYM_BUILD_DIR, "--prefix", m_prefix.path()});
            install.waitForFinished(300000);
            m_installed = install.exitCode() == 0;
            if (!m_installed)
                qWarning("%s", install.readAllStandardError().constData());
        }
        return m_prefix.filePath("bin/gaitsym");
    }

private slots:
    void plainRunLoadsOnlyWhatSimulationNeeds()
    {
        // The 10-step pendulum maps none of the drawing or mesh libraries; a snapshot maps the
        // renderer module and OSMesa, and a Density body the mesh module and assimp.
        QTemporaryDir dir;
        const QStringList plain =
            loadedObjects(GAITSYM_BINARY, {GAITSYM_PENDULUM, "-ST", "0.001"}, dir.path());
        QVERIFY2(plain.contains("libQt6Core.so.6") && plain.contains("libode.so.8"),
                 qPrintable(plain.join(' ')));
        QString which;
        QVERIFY2(!mapsAny(plain, kHeavy + QStringList{"libgaitsym-"}, &which), qPrintable(which));

        const QStringList drawing = loadedObjects(
            GAITSYM_BINARY, {GAITSYM_PENDULUM, "-ST", "0.001", "--snapshot", "0", "s.png"},
            dir.path());
        QVERIFY2(mapsAny(drawing, {"libgaitsym-render.so"}) && mapsAny(drawing, {"libOSMesa"}),
                 qPrintable(drawing.join(' ')));
        QVERIFY(QImage(dir.filePath("s.png")).width() == 1280);

        writeDensityModel(dir);
        const QStringList meshes =
            loadedObjects(GAITSYM_BINARY, {"--check", "density.xml"}, dir.path());
        QVERIFY2(mapsAny(meshes, {"libgaitsym-mesh.so"}) && mapsAny(meshes, {"libassimp"}),
                 qPrintable(meshes.join(' ')));
        QVERIFY(!mapsAny(meshes, {"libOSMesa", "libQt6Gui"}));
    }

    void modulesWorkFromTheInstallTree()
    {
        const QString binary = installedBinary();
        QVERIFY(m_installed);
        QTemporaryDir dir;
        writeDensityModel(dir);
        QProcess installed;
        installed.setWorkingDirectory(dir.path());
        installed.start(binary, {"density.xml", "-ST", "0.02", "--frames", "frames", "--fps",
                                 "100", "--snapshot", "0.01", "snap.png", "--size", "64x48"});
        QVERIFY(installed.waitForFinished(120000));
        const QString err = QString::fromUtf8(installed.readAllStandardError());
        QVERIFY2(installed.exitCode() == 0, qPrintable(err));
        // The mesh's own coordinates place the body: its centre of mass at x = 0.5 m, moving at
        // 1 m/s along the slider for 20 steps of 1 ms.
        QVERIFY2(lastSummaryLine(err).contains("Steps: 20"), qPrintable(err));
        QVERIFY(std::abs(summaryValue(lastSummaryLine(err), "Score:") - 0.52) < 1e-12);
        QCOMPARE(QDir(dir.filePath("frames")).entryList({"frame*.png"}).size(), 3);
        QCOMPARE(QImage(dir.filePath("snap.png")).size(), QSize(64, 48));
        // Without its module, drawing fails naming the file looked for; a plain run works.
        const QString module = m_prefix.filePath("lib/gaitsym/libgaitsym-render.so");
        QVERIFY2(QFile::exists(module), qPrintable(module));
        QVERIFY(QFile::rename(module, module + ".away"));
        QProcess missing;
        missing.setWorkingDirectory(dir.path());
        missing.start(binary, {GAITSYM_PENDULUM, "-ST", "0.001", "--snapshot", "0", "x.png"});
        missing.waitForFinished(60000);
        const QString missingErr = QString::fromUtf8(missing.readAllStandardError());
        QFile::rename(module + ".away", module);
        QCOMPARE(missing.exitCode(), 1);
        QVERIFY2(missingErr.contains("drawing (--frames, --snapshot, --movie) is not available: "
                                     "the module " +
                                     QDir::cleanPath(module) + " could not be loaded"),
                 qPrintable(missingErr));
        QProcess plain;
        plain.start(binary, {GAITSYM_PENDULUM, "-ST", "0.001"});
        plain.waitForFinished(60000);
        QCOMPARE(plain.exitCode(), 0);
    }

    void theModelMayBeAPlainArgument()
    {
        QTemporaryDir dir;
        const QString model = writeModel(dir);
        const Run plain = runGaitsym({model, "-s", "a.bin"}, dir.path());
        const Run withC = runGaitsym({"-c", model, "-s", "b.bin"}, dir.path());
        QCOMPARE(plain.exitCode, 0);
        for (const char *field : {"Score:", "Steps:"})
            QCOMPARE(summaryValue(lastSummaryLine(plain.err), field),
                     summaryValue(lastSummaryLine(withC.err), field));
        const Run check = runGaitsym({"--check", model}, dir.path());
        QCOMPARE(check.exitCode, 0);
        QVERIFY2(check.out.contains(model + ": OK:"), qPrintable(check.out));
        const Run two = runGaitsym({model, model}, dir.path());
        QCOMPARE(two.exitCode, 1);
        QVERIFY(two.err.contains("two model files given"));
        // The subcommand words: a subcommand, not a file, even when a file has that name.
        QFile::copy(model, dir.filePath("batch"));
        const Run batch = runGaitsym({"batch"}, dir.path());
        QCOMPARE(batch.exitCode, 1);
        QVERIFY2(batch.err.contains("gaitsym batch: error: gaitsym batch needs a genome template"),
                 qPrintable(batch.err));
        for (const QString &word : {QString("optimise"), QString("optimize")})
            QCOMPARE(runGaitsym({word, "-c", model}, dir.path()).exitCode, 1);
        QCOMPARE(runGaitsym({"./batch"}, dir.path()).exitCode, 0);
        QCOMPARE(runGaitsym({"-c", "batch"}, dir.path()).exitCode, 0);
        QVERIFY(runGaitsym({"--help"}).out.contains("Usage: gaitsym [options] [MODEL.xml]"));
    }

    void summaryKeysAreSorted()
    {
        QTemporaryDir dir;
        const Run r = runGaitsym({writeModel(dir), "--summary", "s.json"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        QFile f(dir.filePath("s.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QStringList keys;
        static const QRegularExpression key("^    \"(\\w+)\":", QRegularExpression::MultilineOption);
        for (auto it = key.globalMatch(QString::fromUtf8(text)); it.hasNext();)
            keys << it.next().captured(1);
        QVERIFY2(keys.size() == 15, qPrintable(keys.join(' ')));
        QStringList sorted = keys;
        sorted.sort();
        QCOMPARE(keys, sorted);
        const QJsonObject o = QJsonDocument::fromJson(text).object();
        QCOMPARE(o["steps"].toInt(), stepsToPass(0.5, 1e-3));
        QVERIFY(o["numerical_failure"].isBool() && !o["numerical_failure"].toBool());
    }

    void progressLineOnlyOnATerminal()
    {
        // A run of about 1.5 s of wall time (-r ends it): on a terminal the progress line
        // appears after a second and is erased before the summary line; through a pipe, or
        // with -q, there is none.
        QTemporaryDir dir;
        const QString model = writeModel(dir, "", "", "long.xml");
        QFile f(model);
        f.open(QIODevice::ReadOnly);
        QString text = QString::fromUtf8(f.readAll());
        f.close();
        text.replace("TimeLimit=\"0.5\"", "TimeLimit=\"1e6\"");
        f.open(QIODevice::WriteOnly | QIODevice::Truncate);
        f.write(text.toUtf8());
        f.close();
        const QStringList arguments = {model, "-r", "1.6"};
        const TerminalRun terminal = runOnTerminal(arguments, dir.path());
        QVERIFY2(terminal.exitCode == 0, terminal.output.right(400).constData());
        const QByteArray progress = "\r\033[Kgaitsym: t = ";
        QVERIFY2(terminal.output.contains(progress), terminal.output.right(400).constData());
        QVERIFY(terminal.output.contains(" of 1000000.000 s, "));
        QVERIFY(terminal.output.contains(" steps/s, "));
        // Erased before the summary line, which is whole on its own line.
        const qsizetype summary = terminal.output.lastIndexOf("Simulation Time:");
        QVERIFY(summary > 0);
        QVERIFY2(terminal.output.mid(0, summary).endsWith("\r\033[K"),
                 terminal.output.mid(summary - 40, 60).toHex().constData());
        QVERIFY(!terminal.output.mid(summary).contains("gaitsym: t = "));
        const Run piped = runGaitsym(arguments, dir.path());
        QCOMPARE(piped.exitCode, 0);
        QVERIFY(!piped.err.contains("gaitsym: t = ") && !piped.err.contains('\r'));
        QVERIFY(piped.err.endsWith(lastSummaryLine(piped.err) + "\n"));
        const TerminalRun quiet = runOnTerminal(arguments + QStringList{"-q"}, dir.path());
        QCOMPARE(quiet.exitCode, 0);
        QVERIFY2(quiet.output.isEmpty(), quiet.output.constData());
    }

    void batchProgressOnATerminal()
    {
        // 24 rows of a slider run for 20000 steps each: long enough for the line to show.
        QTemporaryDir dir;
        QString text = QString::fromUtf8(kModel);
        text.replace("%GLOBAL%", "").replace("%EXTRA%", "");
        text.replace("TimeLimit=\"0.5\"", "TimeLimit=\"20\"");
        text.replace("LinearVelocity=\"1 0 0\"", "LinearVelocity=\"[[g(0)]] 0 0\"");
        QFile model(dir.filePath("t.xml"));
        QVERIFY(model.open(QIODevice::WriteOnly));
        model.write(text.toUtf8());
        model.close();
        QFile population(dir.filePath("p.tsv"));
        QVERIFY(population.open(QIODevice::WriteOnly));
        for (int i = 1; i <= 24; ++i)
            population.write(QByteArray::number(i) + "\n");
        population.close();
        const TerminalRun terminal = runOnTerminal(
            {"batch", "-c", "t.xml", "--population", "p.tsv", "--out", "r.tsv", "--jobs", "2"},
            dir.path());
        QVERIFY2(terminal.exitCode == 0, terminal.output.right(400).constData());
        QVERIFY2(terminal.output.contains("\r\033[Kgaitsym batch: "),
                 terminal.output.right(400).constData());
        QVERIFY(terminal.output.contains(" of 24 rows, "));
        QVERIFY(terminal.output.contains(" evaluations/s"));
        // The best so far: the fastest slider travels furthest, 24 m/s for 20 s.
        QVERIFY(terminal.output.contains(", best "));
        const qsizetype summary = terminal.output.lastIndexOf("gaitsym batch: 24 rows in r.tsv");
        QVERIFY(summary > 0);
        QVERIFY(terminal.output.mid(0, summary).endsWith("\r\033[K"));
    }
};

GAITSYM_REGISTER_TEST(TestProcess)
#include "tst_process.moc"
