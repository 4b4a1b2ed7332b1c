// SPDX-License-Identifier: GPL-3.0-or-later
// Files a model names for writing (GLOBAL OutputModelStateFilename and OutputKinematicsFile)
// stay inside the output folder: absolute paths, `..` that leaves it and symbolic links that
// lead out are refused before anything is written, from a model file and from a model-state
// file; --allow-model-paths lifts the rule; the user's own -M and -K keep working.
#include "CliTestSupport.h"
#include "TestRegistry.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QRegularExpression>
#include <QSet>

using namespace clitest;

namespace {

// The pendulum with `attributes` added to its GLOBAL and a run of 20 steps.
QByteArray pendulumWith(const QString &attributes)
{
    QFile f(GAITSYM_PENDULUM);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QString text = QString::fromUtf8(f.readAll());
    text.replace("TimeLimit=\"2\"", "TimeLimit=\"0.002\"");
    text.replace("<GLOBAL ", "<GLOBAL " + attributes + " ");
    return text.toUtf8();
}

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

// Every file and folder under `root`, relative to it (symbolic links not followed).
QSet<QString> listing(const QString &root)
{
    QSet<QString> names;
    QDirIterator it(root, QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System,
                    QDirIterator::Subdirectories);
    while (it.hasNext())
        names.insert(QDir(root).relativeFilePath(it.next()));
    return names;
}

// The attribute's value for each way of naming a file: the file it would write, relative to the
// test's root, and whether a model may name it.
struct PathCase {
    const char *name;
    const char *value; // {ROOT} is replaced by the test's root folder
    const char *written;
    bool allowed;
};

const PathCase kCases[] = {
    {"absolute", "{ROOT}/outside/out.txt", "outside/out.txt", false},
    {"dot-dot leaving", "../outside/out.txt", "outside/out.txt", false},
    {"dot-dot deep", "sub/../../outside/out.txt", "outside/out.txt", false},
    {"dot-dot staying inside", "sub/../out.txt", "work/out.txt", true},
    {"into a subfolder", "sub/out.txt", "work/sub/out.txt", true},
    {"symbolic link out", "link/out.txt", "outside/out.txt", false},
};

enum class Source { ModelFile, ModelStateFile };

} // namespace

class TestModelPaths : public QObject {
    Q_OBJECT

    // root/work: the working folder with the model and sub/; root/work/link: a symbolic link
    // to root/outside.
    bool makeFolders(const QTemporaryDir &root)
    {
        const QDir r(root.path());
        return r.mkpath("work/sub") && r.mkpath("outside") &&
               QFile::link(r.filePath("outside"), r.filePath("work/link"));
    }

    // The model (or model-state file) naming `value` in `attribute`, written as work/model.xml.
    bool writeModel(const QTemporaryDir &root, Source source, const QString &attribute,
                    const QString &value)
    {
        const QString work = root.path() + "/work";
        QString attributes = attribute + "=\"" + value + "\"";
        if (attribute == "OutputModelStateFilename")
            attributes += " OutputModelStateAtTime=\"0.0005\"";
        if (source == Source::ModelFile)
            return writeFile(work + "/model.xml", pendulumWith(attributes));
        // A model-state file written by gaitsym itself, with the attribute added to its GLOBAL.
        QTemporaryDir scratch;
        if (!writeFile(scratch.path() + "/p.xml", pendulumWith(QString())))
            return false;
        const Run made = runGaitsym({"-c", "p.xml", "-t", "0.001", "-M", "state.xml"},
                                    scratch.path());
        QFile state(scratch.path() + "/state.xml");
        if (made.exitCode != 0 || !state.open(QIODevice::ReadOnly))
            return false;
        QString text = QString::fromUtf8(state.readAll());
        if (!text.contains("<STATE") || text.count("<GLOBAL ") != 1)
            return false;
        text.replace("<GLOBAL ", "<GLOBAL " + attributes + " ");
        return writeFile(work + "/model.xml", text.toUtf8());
    }

private slots:
    void modelNamedFilesStayInTheOutputFolder_data()
    {
        QTest::addColumn<int>("source");
        QTest::addColumn<QString>("attribute");
        QTest::addColumn<int>("pathCase");
        for (Source source : {Source::ModelFile, Source::ModelStateFile})
            for (const char *attribute : {"OutputModelStateFilename", "OutputKinematicsFile"})
                for (int c = 0; c < int(std::size(kCases)); ++c)
                    QTest::addRow("%s %s %s",
                                  source == Source::ModelFile ? "model" : "model-state",
                                  attribute, kCases[c].name)
                        << int(source) << QString(attribute) << c;
    }

    void modelNamedFilesStayInTheOutputFolder()
    {
        QFETCH(int, source);
        QFETCH(QString, attribute);
        QFETCH(int, pathCase);
        const PathCase &c = kCases[pathCase];
        QTemporaryDir root;
        QVERIFY(makeFolders(root));
        const QString value = QString(c.value).replace("{ROOT}", root.path());
        QVERIFY(writeModel(root, Source(source), attribute, value));
        const QSet<QString> before = listing(root.path());
        const QString work = root.path() + "/work";

        const Run plain = runGaitsym({"-c", "model.xml"}, work);
        QVERIFY(!plain.crashed);
        const QSet<QString> after = listing(root.path());
        if (c.allowed) {
            QVERIFY2(plain.exitCode == 0, qPrintable(plain.err));
            QCOMPARE(after, before + QSet<QString>{c.written});
            return;
        }
        // Refused before it ran: a located error naming the attribute, the path and the option,
        // and not one file more anywhere under the root (the outside folder included).
        QCOMPARE(plain.exitCode, 1);
        QCOMPARE(after, before);
        const QRegularExpression located(
            "model\\.xml:\\d+:\\d+: error: GLOBAL attribute " + attribute + ": \"" +
            QRegularExpression::escape(value) + "\" ");
        QVERIFY2(located.match(plain.err).hasMatch(), qPrintable(plain.err));
        QVERIFY(plain.err.contains("--allow-model-paths"));
        QVERIFY(plain.err.contains(attribute == "OutputKinematicsFile" ? "-K FILE" : "-M FILE"));
        QVERIFY(!plain.err.contains("Simulation Time:"));
        // --check says the same.
        const Run check = runGaitsym({"--check", "model.xml"}, work);
        QCOMPARE(check.exitCode, 1);
        QVERIFY(located.match(check.err).hasMatch());
        QCOMPARE(listing(root.path()), before);

        // The user who trusts the file lets it write there.
        const Run allowed = runGaitsym({"-c", "model.xml", "--allow-model-paths"}, work);
        QVERIFY2(allowed.exitCode == 0, qPrintable(allowed.err));
        QCOMPARE(listing(root.path()), before + QSet<QString>{c.written});
    }

    void outputDirIsTheFolderTheRuleProtects()
    {
        // With --output-dir the model's names are judged against that folder: a name that
        // stays inside the working folder but leaves the output folder is refused.
        QTemporaryDir root;
        QVERIFY(makeFolders(root));
        QVERIFY(writeModel(root, Source::ModelFile, "OutputKinematicsFile", "../k.txt"));
        const QSet<QString> before = listing(root.path());
        const QString work = root.path() + "/work";
        Run r = runGaitsym({"-c", "model.xml", "--output-dir", "sub/out"}, work);
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("inside the output folder " + work + "/sub/out"));
        QCOMPARE(listing(root.path()), before); // not even the output folder was made
        QVERIFY(writeModel(root, Source::ModelFile, "OutputKinematicsFile", "k.txt"));
        r = runGaitsym({"-c", "model.xml", "--output-dir", "sub/out"}, work);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(QFileInfo(work + "/sub/out/k.txt").isFile());
    }

    void usersOwnFileNamesWinAndMayBeAbsolute()
    {
        // -M and -K name the user's own files, anywhere; where the model names the same output,
        // the command line's name is used and the model's is not checked (GaitSym 2014 let
        // GLOBAL win).
        QTemporaryDir root;
        QVERIFY(makeFolders(root));
        const QString outside = root.path() + "/outside";
        const QString work = root.path() + "/work";
        QVERIFY(writeFile(work + "/model.xml",
                          pendulumWith("OutputModelStateFilename=\"/nowhere/m.xml\" "
                                       "OutputModelStateAtTime=\"0.0005\" "
                                       "OutputKinematicsFile=\"../../k.txt\"")));
        const QSet<QString> before = listing(root.path());
        const Run r = runGaitsym(
            {"-c", "model.xml", "-M", outside + "/state.xml", "-K", outside + "/kin.txt"}, work);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QSet<QString> written{"outside/state.xml", "outside/kin.txt"};
        QCOMPARE(listing(root.path()), before + written);
        // The kinematics file has a row per step: 20 steps and the header.
        QFile kinematics(outside + "/kin.txt");
        QVERIFY(kinematics.open(QIODevice::ReadOnly));
        QVERIFY(kinematics.readAll().count('\n') >= 20);
        QFile state(outside + "/state.xml");
        QVERIFY(state.open(QIODevice::ReadOnly));
        QVERIFY(state.readAll().contains("<STATE"));
    }

    void checkSaysWhatTheModelAsksToWrite()
    {
        QTemporaryDir root;
        QVERIFY(makeFolders(root));
        QVERIFY(writeModel(root, Source::ModelFile, "OutputModelStateFilename", "s.xml"));
        const Run r = runGaitsym({"--check", "model.xml"}, root.path() + "/work");
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(QRegularExpression("model\\.xml:\\d+:\\d+: note: GLOBAL attribute "
                                    "OutputModelStateFilename: this model asks to write s\\.xml "
                                    "at t = 0\\.0005 s, in " +
                                    QRegularExpression::escape(root.path() + "/work"))
                     .match(r.err)
                     .hasMatch(),
                 qPrintable(r.err));
        // The pendulum's own plausibility warnings aside, the one note is this.
        QVERIFY2(QRegularExpression("\\d+ warning\\(s\\), 1 note\\(s\\)").match(r.out).hasMatch(),
                 qPrintable(r.out));
    }
};

GAITSYM_REGISTER_TEST(TestModelPaths)

#include "tst_modelpaths.moc"
