// SPDX-License-Identifier: GPL-3.0-or-later
// Construction tools in the window (app/gui/construction/): meshes imported as bodies through
// Model ▸ Import Meshes as Bodies… and New from Geometry, driven as a user drives them, and the
// numbers they write checked against analytic values and the meshes themselves.
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "construction/MeshImport.h"
#include "editing/ModelEditing.h"

#include "config/ModelDescription.h"
#include "config/ModelReferences.h"
#include "config/StringGrammar.h"
#include "config/XmlReader.h"
#include "mesh/MassProperties.h"
#include "mesh/TriangleMesh.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QStandardItemModel>
#include <QTemporaryDir>
#include <QTest>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

using namespace gaitsym;
using namespace gaitsym::gui;
using namespace gaitsym::gui::test;

namespace {

const QString kChimpanzee = GAITSYM_SHARED_DIR "/models/chimpanzee";

// The cube of the issue: 0.25 m across, centred on (0.5, 0.25, 0.125), every coordinate exact
// in single precision; it stands on the floor z = 0.
const Eigen::Vector3d kCubeCentre(0.5, 0.25, 0.125);
constexpr double kCubeSide = 0.25;

enum class Winding { Outward, Inward, Holed };

// An axis-aligned box as an OBJ file: 8 vertices, 12 triangles wound anticlockwise seen from
// outside (or all reversed, or with the top face left out).
QString writeBox(const QString &path, const Eigen::Vector3d &centre, const Eigen::Vector3d &size,
                 Winding winding = Winding::Outward)
{
    QString obj;
    auto corner = [&](int i) {
        return Eigen::Vector3d(centre.x() + (i & 1 ? 0.5 : -0.5) * size.x(),
                               centre.y() + (i & 2 ? 0.5 : -0.5) * size.y(),
                               centre.z() + (i & 4 ? 0.5 : -0.5) * size.z());
    };
    for (int i = 0; i < 8; ++i)
        obj += QString("v %1 %2 %3\n")
                   .arg(corner(i).x(), 0, 'g', 17)
                   .arg(corner(i).y(), 0, 'g', 17)
                   .arg(corner(i).z(), 0, 'g', 17);
    // Each face: its four corners in a cycle, turned so that the normal points out.
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            if (winding == Winding::Holed && axis == 2 && side == 1)
                continue;
            const int bit = 1 << axis, u = 1 << ((axis + 1) % 3), v = 1 << ((axis + 2) % 3);
            const int base = side ? bit : 0;
            int quad[4] = {base, base | u, base | u | v, base | v};
            Eigen::Vector3d outward = Eigen::Vector3d::Zero();
            outward[axis] = side ? 1 : -1;
            const Eigen::Vector3d normal =
                (corner(quad[1]) - corner(quad[0])).cross(corner(quad[2]) - corner(quad[0]));
            if ((normal.dot(outward) < 0) != (winding == Winding::Inward))
                std::swap(quad[1], quad[3]);
            obj += QString("f %1 %2 %3\nf %1 %3 %4\n")
                       .arg(quad[0] + 1)
                       .arg(quad[1] + 1)
                       .arg(quad[2] + 1)
                       .arg(quad[3] + 1);
        }
    writeFile(path, obj.toUtf8());
    return path;
}

QString writeCube(const QString &folder, const QString &name = "cube.obj",
                  Winding winding = Winding::Outward)
{
    return writeBox(folder + "/" + name, kCubeCentre, Eigen::Vector3d::Constant(kCubeSide),
                    winding);
}

bool relativelyClose(double value, double expected, double tolerance = 1e-9)
{
    return std::abs(value - expected) <= tolerance * std::abs(expected);
}

QString describe(const Eigen::Vector3d &v)
{
    return QString("(%1, %2, %3)")
        .arg(v.x(), 0, 'g', 17)
        .arg(v.y(), 0, 'g', 17)
        .arg(v.z(), 0, 'g', 17);
}

// The previous test's imports are unsaved edits: the question before the text is replaced is
// answered Discard.
void discardUnsaved(MainWindow &w)
{
    if (w.document()->isModified())
        answerQuestion(QMessageBox::Discard);
}

// File ▸ New, and its Apply waited for.
bool newModel(MainWindow &w)
{
    if (!QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000))
        return false;
    discardUnsaved(w);
    const int loads = loadsEnded(w);
    return trigger(w, "New") &&
           QTest::qWaitFor([&] { return loadsEnded(w) > loads && w.loadsPending() == 0; }, 30000);
}

// A command that asks for mesh files, answered with `files` and the import dialog with the
// density and form; waits for the Apply. Returns what went wrong, or nothing.
QString importThrough(MainWindow &w, const QString &action, const QStringList &files,
                      double density, const QString &form)
{
    if (!QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000))
        return "earlier loads pending";
    const FileNamePrompts real = fileNamePrompts();
    fileNamePrompts().openFileNames = [files](QWidget *, const QString &, const QString &,
                                              const QString &) { return files; };
    auto answered = answerMeshImport(density, form);
    const int loads = w.loadsCompleted(), fails = w.loadsFailed();
    const bool triggered = trigger(w, action);
    fileNamePrompts() = real;
    if (!triggered)
        return "no " + action + " action";
    if (!*answered)
        return "no import dialog";
    if (!QTest::qWaitFor([&] { return w.loadsPending() == 0 && loadsEnded(w) > loads + fails; },
                         30000))
        return "not applied";
    return w.loadsFailed() > fails ? "the model failed to load" : QString();
}

QString importMeshes(MainWindow &w, const QStringList &files, double density,
                     const QString &form = "ExplicitValues")
{
    return importThrough(w, "Import Meshes as Bodies…", files, density, form);
}

// The editor's text parsed as the window parses it.
ModelDescription parsedText(MainWindow &w)
{
    return parseModelText(w.editor()->toPlainText().toStdString(),
                          w.document()->path().toStdString(), ParseOptions());
}

QString errorsOf(const ModelDescription &model)
{
    QStringList errors;
    for (const Diagnostic &d : model.diagnostics.items())
        if (d.severity == Severity::Error)
            errors << QString::fromStdString(d.message);
    return errors.join("; ");
}

const BodyDescription *bodyOf(const ModelDescription &model, const QString &id)
{
    for (const BodyDescription &b : model.bodies)
        if (QString::fromStdString(b.id) == id)
            return &b;
    return nullptr;
}

std::vector<double> numbersOf(const QString &text)
{
    std::vector<double> out;
    for (const std::string &token : tokenize(text.toStdString()))
        if (auto x = parseNumber(token))
            out.push_back(*x);
    return out;
}

// The cube's mass properties, checked: mass, centre and principal moments within 1e-9 of the
// analytic values, relative; the products of inertia zero within 1e-12.
QString cubeProblems(double mass, const Eigen::Vector3d &centre, const Eigen::Matrix3d &inertia,
                     double density)
{
    const double expectedMass = density * std::pow(kCubeSide, 3);
    const double expectedMoment = expectedMass * kCubeSide * kCubeSide / 6;
    QStringList problems;
    if (!relativelyClose(mass, expectedMass))
        problems << QString("mass %1, not %2").arg(mass, 0, 'g', 17).arg(expectedMass, 0, 'g', 17);
    for (int i = 0; i < 3; ++i)
        if (!relativelyClose(centre[i], kCubeCentre[i]))
            problems << "centre " + describe(centre);
    const Eigen::Vector3d principal =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
    for (int i = 0; i < 3; ++i)
        if (!relativelyClose(principal[i], expectedMoment) ||
            !relativelyClose(inertia(i, i), expectedMoment))
            problems << QString("moment %1 (principal %2), not %3")
                            .arg(inertia(i, i), 0, 'g', 17)
                            .arg(principal[i], 0, 'g', 17)
                            .arg(expectedMoment, 0, 'g', 17);
    for (auto [i, j] : {std::pair{0, 1}, {0, 2}, {1, 2}})
        if (std::abs(inertia(i, j)) > 1e-12 || std::abs(inertia(j, i)) > 1e-12)
            problems << QString("product I%1%2 = %3").arg(i + 1).arg(j + 1).arg(inertia(i, j));
    return problems.join("; ");
}

// BODY MOI's six numbers as the tensor.
Eigen::Matrix3d tensorOf(const std::vector<double> &I)
{
    Eigen::Matrix3d m;
    m << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
    return m;
}

} // namespace

class TestConstruction : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;

private slots:
    void initTestCase()
    {
        m_window = std::make_unique<MainWindow>();
        m_window->resize(1200, 800);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    }

    void cleanupTestCase() { m_window.reset(); }

    // The issue's cube at a given density, written as numbers or as Density: what the parser
    // reads from the text (and, for Density, from the mesh) is the cube's analytic mass, centre
    // and inertia, and the numbers written are too (GaitSym 2014's command line reads only them).
    void cubeHasTheAnalyticMassProperties_data()
    {
        QTest::addColumn<QString>("form");
        QTest::newRow("explicit values") << "ExplicitValues";
        QTest::newRow("Density") << "DensityAttribute";
    }

    void cubeHasTheAnalyticMassProperties()
    {
        QFETCH(QString, form);
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString cube = writeCube(dir.path());
        const double density = 1234.5;
        QVERIFY(newModel(w));
        const QString problem = importMeshes(w, {cube}, density, form);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));

        const bool densityForm = form == "DensityAttribute";
        QCOMPARE(attributeOf(w, "BODY", "cube", "Density"),
                 densityForm ? QString("1234.5") : QString("-1"));
        QCOMPARE(attributeOf(w, "BODY", "cube", "GraphicFile"), QFileInfo(cube).absoluteFilePath());
        // GaitSym 2014's required attributes, all written.
        for (const char *attribute : {"ID", "Mass", "MOI", "Position", "Quaternion",
                                      "LinearVelocity", "AngularVelocity", "Scale", "Offset"})
            QVERIFY2(!attributeOf(w, "BODY", "cube", attribute).isEmpty(), attribute);
        QCOMPARE(attributeOf(w, "BODY", "cube", "Quaternion"), QString("1 0 0 0"));

        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        const BodyDescription *body = bodyOf(model, "cube");
        QVERIFY(body);
        QCOMPARE(body->density, densityForm ? density : -1.0);
        QString wrong = cubeProblems(body->mass, body->position, body->inertia, density);
        QVERIFY2(wrong.isEmpty(), qPrintable("parsed: " + wrong));
        // The numbers in the text.
        const auto mass = numbersOf(attributeOf(w, "BODY", "cube", "Mass"));
        const auto moi = numbersOf(attributeOf(w, "BODY", "cube", "MOI"));
        const auto position = numbersOf(attributeOf(w, "BODY", "cube", "Position"));
        QCOMPARE(mass.size(), size_t(1));
        QCOMPARE(moi.size(), size_t(6));
        QCOMPARE(position.size(), size_t(3));
        wrong = cubeProblems(mass[0], Eigen::Vector3d(position[0], position[1], position[2]),
                             tensorOf(moi), density);
        QVERIFY2(wrong.isEmpty(), qPrintable("written: " + wrong));
        // The mesh is drawn where its file has it: the Offset undoes the centre.
        const auto offset = numbersOf(attributeOf(w, "BODY", "cube", "Offset"));
        QCOMPARE(offset.size(), size_t(3));
        QVERIFY((Eigen::Vector3d(offset[0], offset[1], offset[2]) + kCubeCentre).norm() < 1e-12);

        // The model's first body is the scored and followed one.
        QCOMPARE(attributeOf(w, "GLOBAL", "", "DistanceTravelledBodyID"), QString("cube"));
        QCOMPARE(attributeOf(w, "INTERFACE", "", "TrackBodyID"), QString("cube"));
        QCOMPARE(w.modelInfo().bodies, QStringList{"cube"});
        QCOMPARE(findAction(w, "Undo Import Mesh cube.obj") != nullptr, true);
        // In the view, the mesh's box is the cube's, in world coordinates.
        QVERIFY(QTest::qWaitFor(
            [&] {
                const auto s = w.viewport()->currentScene();
                return s && s->bodies.size() == 1 && s->bodies[0].mesh;
            },
            10000));
        const scene::Body &drawn = w.viewport()->currentScene()->bodies[0];
        const Eigen::Vector3d low = drawn.pose.position + drawn.mesh->bounds.min();
        const Eigen::Vector3d high = drawn.pose.position + drawn.mesh->bounds.max();
        const Eigen::Vector3d half = Eigen::Vector3d::Constant(kCubeSide / 2);
        QVERIFY2((low - (kCubeCentre - half)).norm() < 1e-6 &&
                     (high - (kCubeCentre + half)).norm() < 1e-6,
                 qPrintable(describe(low) + " to " + describe(high)));
    }

    // The shared chimpanzee's 12 bone meshes (its README: the limb files are GaitSym2019's bone
    // meshes; BoneTrunk.obj is a stand-in ellipsoid, not a bone) imported together keep their
    // relative placement: the bodies' centres differ as the meshes' centres of mass do. With
    // numbers, all of them move by one vertical offset that puts the lowest vertex on the
    // floor; with Density, none moves.
    void chimpanzeeBonesKeepTheirPlacement_data()
    {
        QTest::addColumn<QString>("form");
        QTest::newRow("explicit values") << "ExplicitValues";
        QTest::newRow("Density") << "DensityAttribute";
    }

    void chimpanzeeBonesKeepTheirPlacement()
    {
        QFETCH(QString, form);
        MainWindow &w = *m_window;
        QStringList files;
        for (const QString &name : QDir(kChimpanzee).entryList({"Bone*.obj"}, QDir::Files))
            if (name != "BoneTrunk.obj")
                files << kChimpanzee + "/" + name;
        QCOMPARE(files.size(), 12);
        // Each mesh measured here, on its own.
        std::vector<Eigen::Vector3d> centres;
        std::vector<double> volumes;
        double lowest = 1e300;
        for (const QString &file : files) {
            std::string error;
            const auto mesh = loadTriangleMesh(file.toStdString(), MeshLimits(), error);
            QVERIFY2(mesh, error.c_str());
            QVERIFY(checkClosure(*mesh).closed());
            const MassProperties measured = computeMassProperties(*mesh, 1000);
            centres.push_back(measured.centreOfMass);
            volumes.push_back(measured.volume);
            for (const Eigen::Vector3d &v : mesh->vertices)
                lowest = std::min(lowest, v.z());
        }

        QVERIFY(newModel(w));
        const QString problem = importMeshes(w, files, 1100, form);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        QVERIFY(findAction(w, "Undo Import 12 Meshes"));
        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        QCOMPARE(model.bodies.size(), size_t(12));
        std::vector<Eigen::Vector3d> positions;
        for (const QString &file : files) {
            const BodyDescription *body = bodyOf(model, QFileInfo(file).completeBaseName());
            QVERIFY2(body, qPrintable(file));
            QVERIFY2(relativelyClose(body->mass, 1100 * volumes[positions.size()]),
                     qPrintable(file));
            positions.push_back(body->position);
        }
        const Eigen::Vector3d shift = positions[0] - centres[0];
        QVERIFY2(std::abs(shift.x()) < 1e-15 && std::abs(shift.y()) < 1e-15,
                 qPrintable(describe(shift)));
        if (form == "ExplicitValues")
            QVERIFY2(
                std::abs(lowest + shift.z()) < 1e-12,
                qPrintable(QString("the lowest vertex ends at z = %1").arg(lowest + shift.z())));
        else
            QCOMPARE(shift.z(), 0.0);
        for (size_t i = 1; i < centres.size(); ++i) {
            const Eigen::Vector3d apart = (positions[i] - positions[0]) - (centres[i] - centres[0]);
            QVERIFY2(apart.norm() < 1e-12, qPrintable(files[int(i)] + ": " + describe(apart)));
        }
    }

    // A mesh with a hole, and one wound inside out: the dialog says what is wrong with each and
    // offers a reversed winding (only where that makes a solid) or a box of its bounds; with the
    // choices as offered, the holed one becomes a box and the other a Clockwise body.
    void meshesThatBoundNoSolidOfferClockwiseOrABox_data()
    {
        QTest::addColumn<QString>("form");
        QTest::newRow("explicit values") << "ExplicitValues";
        QTest::newRow("Density") << "DensityAttribute";
    }

    void meshesThatBoundNoSolidOfferClockwiseOrABox()
    {
        QFETCH(QString, form);
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString holed = writeCube(dir.path(), "holed.obj", Winding::Holed);
        const QString inward = writeCube(dir.path(), "inward.obj", Winding::Inward);
        QVERIFY(newModel(w));

        QString holedProblem, inwardProblem;
        QList<std::pair<int, bool>> holedChoices, inwardChoices; // repair, enabled
        int holedDefault = -1, inwardDefault = -1;
        auto offered = whenModalNamed("MeshImportDialog", [&](QWidget *modal) {
            auto read = [&](const QString &file, QString &problem,
                            QList<std::pair<int, bool>> &choices, int &chosen) {
                if (auto *label = modal->findChild<QLabel *>("Problem:" + file))
                    problem = label->text();
                auto *box = modal->findChild<QComboBox *>("Repair:" + file);
                if (!box)
                    return;
                auto *items = qobject_cast<QStandardItemModel *>(box->model());
                for (int i = 0; i < box->count(); ++i)
                    choices.append(
                        {box->itemData(i).toInt(), items && items->item(i)->isEnabled()});
                chosen = box->currentData().toInt();
            };
            read("holed.obj", holedProblem, holedChoices, holedDefault);
            read("inward.obj", inwardProblem, inwardChoices, inwardDefault);
            static_cast<QDialog *>(modal)->reject();
        });
        const FileNamePrompts real = fileNamePrompts();
        fileNamePrompts().openFileNames = [&](QWidget *, const QString &, const QString &,
                                              const QString &) {
            return QStringList{holed, inward};
        };
        const QString before = w.editor()->toPlainText();
        QVERIFY(trigger(w, "Import Meshes as Bodies…"));
        fileNamePrompts() = real;
        QVERIFY(*offered);
        QCOMPARE(w.editor()->toPlainText(), before); // cancelled: nothing changed
        QVERIFY2(holedProblem.contains("not a closed") &&
                     holedProblem.contains("4 edge(s) belong to only one triangle"),
                 qPrintable(holedProblem));
        QVERIFY2(inwardProblem.contains("wound clockwise seen from outside"),
                 qPrintable(inwardProblem));
        const int clockwise = int(MeshRepair::Clockwise), box = int(MeshRepair::BoundingBox),
                  leaveOut = int(MeshRepair::LeaveOut);
        using Choices = QList<std::pair<int, bool>>;
        QCOMPARE(holedChoices, (Choices{{clockwise, false}, {box, true}, {leaveOut, true}}));
        QCOMPARE(inwardChoices, (Choices{{clockwise, true}, {box, true}, {leaveOut, true}}));
        QCOMPARE(holedDefault, box);
        QCOMPARE(inwardDefault, clockwise);

        // Imported as offered.
        const double density = 2000;
        const QString problem = importMeshes(w, {holed, inward}, density, form);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        // The holed cube's box is the cube itself; numbers, since Density would measure the mesh.
        const BodyDescription *boxed = bodyOf(model, "holed");
        const BodyDescription *reversed = bodyOf(model, "inward");
        QVERIFY(boxed && reversed);
        QCOMPARE(attributeOf(w, "BODY", "holed", "Density"), QString("-1"));
        QCOMPARE(attributeOf(w, "BODY", "holed", "Clockwise"), QString());
        QString wrong = cubeProblems(boxed->mass, boxed->position, boxed->inertia, density);
        QVERIFY2(wrong.isEmpty(), qPrintable("box: " + wrong));
        QCOMPARE(attributeOf(w, "BODY", "inward", "Clockwise"), QString("true"));
        QCOMPARE(attributeOf(w, "BODY", "inward", "Density"),
                 form == "DensityAttribute" ? QString("2000") : QString("-1"));
        wrong = cubeProblems(reversed->mass, reversed->position, reversed->inertia, density);
        QVERIFY2(wrong.isEmpty(), qPrintable("reversed: " + wrong));
    }

    // The import is one undo step, named for it; Undo gives the text back exactly (the new
    // bodies went after the last BODY, and a name already taken was made unique), Redo again.
    void oneUndoStepRestoresTheTextExactly()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = dir.filePath("model.xml");
        QVERIFY(writeFile(model, R"xml(<?xml version="1.0"?>
<GAITSYMODE>
    <IOCONTROL OldStyleInputs="false"/>
    <GLOBAL IntegrationStepSize="1e-4" GravityVector="0 0 -9.81" ContactMaxCorrectingVel="100"
            ContactSurfaceLayer="0.001" AllowInternalCollisions="false" BMR="0" TimeLimit="1"
            MechanicalEnergyLimit="0" MetabolicEnergyLimit="0" FitnessType="DistanceTravelled"
            ERP="0.2" CFM="1e-10" DistanceTravelledBodyID="cube"/>
    <INTERFACE TrackBodyID="cube"/>
    <ENVIRONMENT Plane="0 0 1 0.5"/>
    <BODY ID="cube" Mass="1" MOI="0.01 0.01 0.01 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
          LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
    <!-- after the bodies -->
    <MARKER ID="Top" BodyID="cube" Position="cube 0 0 0.1"/>
</GAITSYMODE>
)xml"));
        discardUnsaved(w);
        QVERIFY(openAndWait(w, model));
        const QString before = w.editor()->toPlainText();
        const QString cube = writeCube(dir.path());
        QDir().mkdir(dir.filePath("meshes"));
        const QString other = writeCube(dir.filePath("meshes"), "cube.obj");
        QString problem = importMeshes(w, {cube, other}, 1000);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        const QString after = w.editor()->toPlainText();
        // After the last BODY, each on a line of its own with its indentation; the settings
        // keep the body they named; meshes beside the model are named relative to it.
        const qsizetype bodyEnd = before.indexOf("AngularVelocity=\"0 0 0\"/>") + 25;
        QCOMPARE(after.left(bodyEnd), before.left(bodyEnd));
        QVERIFY2(
            after.mid(bodyEnd).startsWith("\n    <BODY ID=\"cube_2\" GraphicFile=\"cube.obj\""),
            qPrintable(after.mid(bodyEnd, 200)));
        QVERIFY(after.contains("<BODY ID=\"cube_3\" GraphicFile=\"meshes/cube.obj\""));
        QCOMPARE(attributeOf(w, "GLOBAL", "", "DistanceTravelledBodyID"), QString("cube"));
        // Two meshes on the floor z = 0.5: both lifted by 0.5.
        QCOMPARE(attributeOf(w, "BODY", "cube_2", "Position"), QString("0.5 0.25 0.625"));
        QCOMPARE(attributeOf(w, "BODY", "cube_3", "Position"), QString("0.5 0.25 0.625"));
        QCOMPARE(w.modelInfo().bodies.size(), 3);

        QVERIFY(findAction(w, "Undo Import 2 Meshes"));
        QVERIFY(trigger(w, "Undo Import 2 Meshes"));
        QCOMPARE(w.editor()->toPlainText(), before);
        QVERIFY(!w.editor()->document()->isUndoAvailable());
        QVERIFY(trigger(w, "Redo Import 2 Meshes"));
        QCOMPARE(w.editor()->toPlainText(), after);
    }

    // New from Geometry is File ▸ New followed by the import: its dialog's choices apply, the
    // model is named after the first mesh, and one Undo leaves File ▸ New's model.
    void newFromGeometryIsNewThenImport()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString cube = writeCube(dir.path(), "first.obj");
        const QString second =
            writeBox(dir.filePath("second.obj"), {2, 0, 1}, {0.5, 0.5, 1.0}); // from z = 0.5
        discardUnsaved(w);
        const QString problem =
            importThrough(w, "New from Geometry…", {cube, second}, 500, "ExplicitValues");
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        QVERIFY(w.document()->path().endsWith("/first.xml"));
        QVERIFY(w.document()->isTemporary());
        QCOMPARE(w.modelInfo().bodies, QStringList({"first", "second"}));
        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        const QString wrong =
            cubeProblems(bodyOf(model, "first")->mass, bodyOf(model, "first")->position,
                         bodyOf(model, "first")->inertia, 500);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        QCOMPARE(bodyOf(model, "second")->mass, 500 * 0.25);
        QCOMPARE(attributeOf(w, "GLOBAL", "", "DistanceTravelledBodyID"), QString("first"));
        QVERIFY(trigger(w, "Undo Import 2 Meshes"));
        QVERIFY(!w.editor()->toPlainText().contains("<BODY"));
        QVERIFY(w.editor()->toPlainText().contains("New from Geometry"));
        QVERIFY(!w.editor()->document()->isUndoAvailable());
    }

    // A file that is not a mesh: nothing is imported, and the user is told which and why.
    void anUnreadableFileImportsNothing()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString cube = writeCube(dir.path());
        const QString bad = dir.filePath("notes.obj");
        QVERIFY(writeFile(bad, "this is not a mesh\n"));
        QVERIFY(newModel(w));
        const QString before = w.editor()->toPlainText();
        QString told;
        auto asked = answerQuestion(QMessageBox::Ok, &told);
        const FileNamePrompts real = fileNamePrompts();
        fileNamePrompts().openFileNames = [&](QWidget *, const QString &, const QString &,
                                              const QString &) {
            return QStringList{cube, bad};
        };
        QVERIFY(trigger(w, "Import Meshes as Bodies…"));
        fileNamePrompts() = real;
        QVERIFY(*asked);
        QVERIFY2(told.contains("Nothing was imported") && told.contains("notes.obj"),
                 qPrintable(told));
        QCOMPARE(w.editor()->toPlainText(), before);
    }
};

int runConstructionTests(int argc, char **argv)
{
    TestConstruction test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_construction.moc"
