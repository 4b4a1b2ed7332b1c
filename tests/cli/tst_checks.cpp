// SPDX-License-Identifier: GPL-3.0-or-later
// The plausibility checks from the command line: --check reports them (and --strict makes them
// errors), the bundled examples and the shared chimpanzee give none, a plain run computes none
// and reads no mesh for them, and --ignore-warning and the limit options work.
#include "CliTestSupport.h"
#include "TestRegistry.h"

#include <QDir>
#include <QFile>

using namespace clitest;

namespace {

bool writeText(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

// A 1 kg ball (density 1000 kg/m^3 as a solid sphere of radius 0.062 m) hanging from a hinge
// with no stops, drawn with a cube mesh of side 0.2 m (moments per unit mass 1/150 m^2, a
// factor of 4.3 from the ball's 0.00154).
const char *kHangingBall = R"xml(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false"
 BMR="0" TimeLimit="0.001" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
 DistanceTravelledBodyID="Ball" FitnessType="DistanceTravelled"/>
<BODY ID="Ball" Mass="1" MOI="0.00154 0.00154 0.00154 0 0 0" Position="World 0 0 1"
 Quaternion="World 1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0" GraphicFile="cube.obj"/>
<JOINT ID="Pivot" Type="Hinge" Body1ID="World" Body2ID="Ball" HingeAnchor="World 0 0 1.05"
 HingeAxis="World 0 1 0"/>
</GAITSYMODE>
)xml";

const char *kCubeMesh = "v -0.1 -0.1 -0.1\nv 0.1 -0.1 -0.1\nv 0.1 0.1 -0.1\nv -0.1 0.1 -0.1\n"
                    "v -0.1 -0.1 0.1\nv 0.1 -0.1 0.1\nv 0.1 0.1 0.1\nv -0.1 0.1 0.1\n"
                    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                    "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

} // namespace

class TestChecks : public QObject {
    Q_OBJECT

private slots:
    void checkReportsAndStrictRefuses()
    {
        QTemporaryDir dir;
        QVERIFY(writeText(dir.filePath("model.xml"), kHangingBall));
        QVERIFY(writeText(dir.filePath("cube.obj"), kCubeMesh));
        Run r = runGaitsym({"--check", "model.xml"}, dir.path());
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.contains("model.xml:10:1: warning: JOINT \"Pivot\": the Hinge has no stops "
                                "(ParamLoStop, ParamHiStop), so it swings freely; plausible: "
                                "stops within ±π of the start angle [hinge-no-stops]"),
                 qPrintable(r.err));
        QVERIFY(r.out.contains("1 warning(s), 0 note(s)"));
        r = runGaitsym({"--check", "--strict", "model.xml"}, dir.path());
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains(": error: JOINT \"Pivot\""));
        // Silenced by name, on the command line or in IOCONTROL.
        r = runGaitsym({"--check", "--strict", "--ignore-warning", "hinge-no-stops", "model.xml"},
                       dir.path());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("0 warning(s)"));
        QByteArray ignoring = kHangingBall;
        ignoring.replace("OldStyleInputs=\"false\"",
                         "OldStyleInputs=\"false\" IgnoreWarnings=\"hinge-no-stops\"");
        QVERIFY(writeText(dir.filePath("ignoring.xml"), ignoring));
        r = runGaitsym({"--check", "--strict", "ignoring.xml"}, dir.path());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        r = runGaitsym({"--check", "--ignore-warning", "hinge-stops", "model.xml"}, dir.path());
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("unknown warning name \"hinge-stops\"; expected one of "
                               "hinge-no-stops,"));
    }

    void limitsAreOptions()
    {
        QTemporaryDir dir;
        QVERIFY(writeText(dir.filePath("model.xml"), kHangingBall));
        QVERIFY(writeText(dir.filePath("cube.obj"), kCubeMesh));
        // The mesh's moments per unit mass are 4.329 times the ball's (assimp reads floats):
        // within 20, not within 4.
        Run r = runGaitsym({"--check", "model.xml", "--inertia-mesh-factor", "4"}, dir.path());
        QVERIFY2(r.err.contains("by a factor of 4.329004") && r.err.contains("[inertia-vs-mesh]"),
                 qPrintable(r.err));
        r = runGaitsym({"--check", "model.xml", "--inertia-mesh-factor", "4.4"}, dir.path());
        QVERIFY(!r.err.contains("[inertia-vs-mesh]"));
        // The ball's ellipsoid density: 1 kg in a sphere of radius sqrt(2.5 × 0.00154).
        const double radius = std::sqrt(2.5 * 0.00154);
        const double density = 1 / (4.0 / 3.0 * M_PI * radius * radius * radius);
        r = runGaitsym({"--check", "model.xml", "--plausible-density", "1100,2000"}, dir.path());
        QVERIFY2(r.err.contains("a density of " + QString::number(density, 'g', 12)),
                 qPrintable(r.err));
        r = runGaitsym({"--check", "model.xml", "--plausible-density", "900,2000"}, dir.path());
        QVERIFY(!r.err.contains("[implausible-density]"));
        r = runGaitsym({"--check", "model.xml", "--plausible-density", "2000,1000"}, dir.path());
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("--plausible-density needs two densities MIN,MAX"));
        // The anchor is 0.05 m above the ball's centre, inside the mesh's box: 0 sizes away.
        r = runGaitsym({"--check", "model.xml", "--anchor-distance", "0"}, dir.path());
        QVERIFY(!r.err.contains("[anchor-far]"));
    }

    void plainRunComputesNoCheckAndReadsNoMesh()
    {
        QTemporaryDir dir;
        QVERIFY(writeText(dir.filePath("model.xml"), kHangingBall));
        QVERIFY(writeText(dir.filePath("cube.obj"), kCubeMesh));
        const Run plain = runGaitsym({"model.xml"}, dir.path());
        QCOMPARE(plain.exitCode, 0);
        QVERIFY(!plain.err.contains("warning"));
        // Neither the mesh module nor assimp is loaded by a plain run; --check loads them to
        // compare the inertia with the mesh.
        QString which;
        const QStringList run = loadedObjects(GAITSYM_BINARY, {"model.xml"}, dir.path());
        QVERIFY(!run.isEmpty());
        QVERIFY2(!mapsAny(run, {"libgaitsym-mesh", "libassimp"}, &which), qPrintable(which));
        const QStringList check = loadedObjects(GAITSYM_BINARY, {"--check", "model.xml"}, dir.path());
        QVERIFY(mapsAny(check, {"libgaitsym-mesh.so"}));
        // A missing mesh: nothing to compare, and still nothing said in a plain run.
        QVERIFY(QFile::remove(dir.filePath("cube.obj")));
        const Run missing = runGaitsym({"model.xml"}, dir.path());
        QCOMPARE(missing.exitCode, 0);
        QVERIFY(!missing.err.contains("warning"));
    }

    void bundledExamplesAndTheChimpanzeeArePlausible_data()
    {
        QTest::addColumn<QString>("model");
        QTest::addColumn<int>("notes");
        QTest::newRow("hopper") << GAITSYM_EXAMPLES_DIR "/hopper.xml" << 0;
        QTest::newRow("walker") << GAITSYM_EXAMPLES_DIR "/walker.xml" << 0;
        // One note for the corrections not in force, one for the undriven muscles.
        QTest::newRow("chimpanzee") << GAITSYM_SHARED_DIR "/models/chimpanzee/model.xml" << 2;
    }

    void bundledExamplesAndTheChimpanzeeArePlausible()
    {
        QFETCH(QString, model);
        QFETCH(int, notes);
        if (!QFileInfo::exists(model))
            QSKIP("the model is not present");
        const Run r = runGaitsym({"--check", "--strict", model});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QString("0 warning(s), %1 note(s)").arg(notes)), qPrintable(r.out));
        if (notes == 2)
            QVERIFY(r.err.contains("90 of the 102 muscles have no DRIVER") &&
                    r.err.contains("[undriven-muscles]"));
    }
};

GAITSYM_REGISTER_TEST(TestChecks)

#include "tst_checks.moc"
