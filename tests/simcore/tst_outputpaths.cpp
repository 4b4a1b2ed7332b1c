// SPDX-License-Identifier: GPL-3.0-or-later
// The rule for files a model names for writing (io/OutputPaths.h): the path arithmetic on its
// own, and a Simulation that is not built while a model-named file would leave its folder.
#include "TestModels.h"
#include "TestRegistry.h"

#include "io/OutputPaths.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

using namespace gaitsym;
using namespace gaitsym::test;

class TestOutputPaths : public QObject {
    Q_OBJECT

    static std::string ball(const std::string &id = "Ball")
    {
        return "<BODY ID=\"" + id +
               "\" Mass=\"1\" MOI=\"0.1 0.1 0.1 0 0 0\" Position=\"World 0 0 1\" "
               "Quaternion=\"World 1 0 0 0\" LinearVelocity=\"0 0 0\" "
               "AngularVelocity=\"0 0 0\"/>\n";
    }

private slots:
    void relativePathsInsideTheFolderAreAllowed()
    {
        QTemporaryDir dir;
        const std::string folder = dir.path().toStdString();
        QVERIFY(QDir(dir.path()).mkpath("sub"));
        for (const char *inside : {"a.xml", "sub/a.xml", "sub/../a.xml", "./a.xml",
                                   "missing/../a.xml", "sub/deeper/not/made/a.xml"})
            QVERIFY2(pathLeavesFolder(inside, folder).empty(), inside);
    }

    void absolutePathsAndDotDotOutAreRefused()
    {
        QTemporaryDir dir;
        const std::string folder = dir.path().toStdString();
        QCOMPARE(pathLeavesFolder("/tmp/a.xml", folder), std::string("is an absolute path"));
        for (const char *out : {"../a.xml", "sub/../../a.xml", "..",
                                "a/b/../../../c.xml"})
            QCOMPARE(pathLeavesFolder(out, folder),
                     std::string("leaves the output folder through .."));
        // A route out and back in is judged by where it ends, as the rule says: once
        // `..` is resolved it names a file inside.
        const std::string back = "../" + QDir(dir.path()).dirName().toStdString() + "/a.xml";
        QVERIFY(pathLeavesFolder(back, folder).empty());
        for (const char *self : {".", "sub/..", ""})
            QCOMPARE(pathLeavesFolder(self, folder),
                     std::string("names the output folder itself, not a file in it"));
    }

    void symbolicLinksAreFollowedWhereTheyExist()
    {
        QTemporaryDir dir, outside;
        const std::string folder = dir.path().toStdString();
        QVERIFY(QFile::link(outside.path(), dir.filePath("out")));
        QVERIFY(QFile::link(dir.filePath("."), dir.filePath("self")));
        QVERIFY(QFile::link(outside.filePath("f.txt"), dir.filePath("file.txt")));
        const std::string reason = pathLeavesFolder("out/a.xml", folder);
        QVERIFY2(reason.rfind("leads out of the output folder through a symbolic link, to ", 0) ==
                     0,
                 reason.c_str());
        QVERIFY(reason.find(QDir(outside.path()).canonicalPath().toStdString()) !=
                std::string::npos);
        // A link to a file outside is followed by a writer that opens it: refused too.
        QVERIFY(!pathLeavesFolder("file.txt", folder).empty());
        // A link that stays inside is fine.
        QVERIFY(pathLeavesFolder("self/a.xml", folder).empty());
        // The folder is judged by where it really is, links in its own name resolved.
        QVERIFY(pathLeavesFolder("a.xml", folder + "/self").empty());
    }

    void simulationIsNotBuiltWhileAModelNamedFileLeavesTheFolder()
    {
        QTemporaryDir dir;
        SimulationOptions options;
        options.outputDirectory = dir.path().toStdString();
        const ModelDescription d = parse(model(
            ball(), globalElement("OutputModelStateFilename=\"../s.xml\" "
                                  "OutputModelStateAtTime=\"0.5\" OutputKinematicsFile=\"k.txt\"")));
        QVERIFY(!d.diagnostics.hasErrors());
        try {
            Simulation sim(d, options);
            QFAIL("built a model that names a file outside its folder");
        } catch (const ModelError &e) {
            const auto &items = e.diagnostics().items();
            QCOMPARE(e.diagnostics().errorCount(), 1);
            auto error = std::find_if(items.begin(), items.end(), [](const Diagnostic &x) {
                return x.severity == Severity::Error;
            });
            QCOMPARE(error->attribute, std::string("OutputModelStateFilename"));
            QCOMPARE(error->location.line, 4); // the GLOBAL's line in model()
            QVERIFY(error->location.column > 1);
            QVERIFY(error->message.find("--allow-model-paths") != std::string::npos);
        }
        // Not a file was made, not even the allowed kinematics file.
        QCOMPARE(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).size(), 0);

        // The user's own name wins and the model's is not checked.
        options.modelStateNamedByUser = true;
        options.modelState.fileName = "mine.xml";
        QVERIFY(modelOutputDiagnostics(d, options).errorCount() == 0);
        options.modelStateNamedByUser = false;
        options.allowModelPaths = true;
        const DiagnosticList allowed = modelOutputDiagnostics(d, options);
        QCOMPARE(allowed.errorCount(), 0);
        QCOMPARE(allowed.noteCount(), 2);
        QCOMPARE(allowed.items()[0].message,
                 "this model asks to write ../s.xml at t = 0.5 s, in " +
                     QDir(dir.path()).canonicalPath().toStdString());
        QCOMPARE(allowed.items()[1].message,
                 "this model asks to write k.txt before every step, in " +
                     QDir(dir.path()).canonicalPath().toStdString());
    }

    void dumpFileNamesMadeFromIDsStayInTheFolder()
    {
        QTemporaryDir dir;
        SimulationOptions options;
        options.outputDirectory = dir.path().toStdString();
        const std::string text = model(ball() + ball("../Escape"));
        auto sim = load(text, options);
        QVERIFY(sim);
        std::string error;
        QVERIFY(sim->enableDump("../Escape", &error).empty());
        QVERIFY2(error.find("leaves the output folder through ..") != std::string::npos,
                 error.c_str());
        QVERIFY(!QFile::exists(dir.filePath("../Escape.dump")));
        error.clear();
        QCOMPARE(sim->enableDump("Ball", &error).size(), size_t(1));
        QVERIFY(error.empty());
        sim->flushDumps();
        QVERIFY(QFile::exists(dir.filePath("Ball.dump")));
    }
};

GAITSYM_REGISTER_TEST(TestOutputPaths)

#include "tst_outputpaths.moc"
