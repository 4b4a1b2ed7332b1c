// SPDX-License-Identifier: GPL-3.0-or-later
// docs/gui.md's worked example, done as a user does it: the bone meshes of
// resources/examples/biped/ through File ▸ New from Geometry…, their markers from the CSV file
// beside them, hips and knees, muscles, drivers and a foot contact through the element dialogs
// from those markers, Model ▸ Mirror Every Left Element… for the right side, then Run and Save
// As. The numbers the page quotes are checked here. With GAITSYM_WORKED_EXAMPLE_PICTURES set to
// a folder, the window's picture after each step is saved there
// (tools/screenshot-worked-example.sh).
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PlotDock.h"
#include "editing/ElementDialog.h"

#include "config/ModelDescription.h"
#include "config/ModelReferences.h"
#include "config/XmlReader.h"
#include "sim/Simulation.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QLineEdit>
#include <QListWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <cmath>

using namespace gaitsym;
using namespace gaitsym::gui;
using namespace gaitsym::gui::test;

namespace {

const QString kBiped = GAITSYM_RESOURCE_DIR "/examples/biped";
constexpr double kDensity = 1000; // kg/m³, typed into the import dialog

// The boxes tools/make-biped-meshes.py writes: centre and size (m).
struct Box {
    const char *body;
    Eigen::Vector3d centre, size;
};
const Box kBoxes[] = {
    {"Pelvis", {0, 0, 0.9}, {0.2, 0.3, 0.1}},
    {"LeftThigh", {0, 0.1, 0.65}, {0.08, 0.08, 0.38}},
    {"LeftShank", {0, 0.1, 0.25}, {0.06, 0.06, 0.38}},
};

// markers.csv's rows, in world coordinates.
struct Marker {
    const char *id, *body;
    Eigen::Vector3d world;
};
const Marker kMarkers[] = {
    {"LeftHipCentre", "LeftThigh", {0, 0.1, 0.85}},
    {"LeftHipLateral", "LeftThigh", {0, 0.15, 0.85}},
    {"LeftKneeCentre", "LeftShank", {0, 0.1, 0.45}},
    {"LeftKneeLateral", "LeftShank", {0, 0.15, 0.45}},
    {"LeftFootCentre", "LeftShank", {0, 0.1, 0.06}},
    {"LeftHipExtensorOrigin", "Pelvis", {-0.1, 0.1, 0.9}},
    {"LeftHipExtensorInsertion", "LeftThigh", {-0.04, 0.1, 0.7}},
    {"LeftKneeExtensorOrigin", "LeftThigh", {0.04, 0.1, 0.75}},
    {"LeftKneeExtensorInsertion", "LeftShank", {0.03, 0.1, 0.38}},
};

// The run: 0.5 s of File ▸ New's GLOBAL's 1e-4 s steps, ended by the first step past the
// limit, the 5001st.
constexpr double kRunTime = 0.5;
constexpr long long kRunSteps = 5001;

// Vertices are single precision in the mesh reader: 1e-6 m covers their rounding.
constexpr double kMeshTolerance = 1e-6;

Eigen::Vector3d mirrored(Eigen::Vector3d v)
{
    v.y() = -v.y();
    return v;
}

QString describe(const Eigen::Vector3d &v)
{
    return QString("(%1, %2, %3)")
        .arg(v.x(), 0, 'g', 12)
        .arg(v.y(), 0, 'g', 12)
        .arg(v.z(), 0, 'g', 12);
}

// What is wrong with `value` against `expected`, or nothing.
QString offBy(const QString &what, const Eigen::Vector3d &value, const Eigen::Vector3d &expected,
              double tolerance)
{
    if ((value - expected).norm() <= tolerance)
        return {};
    return what + " is " + describe(value) + ", not " + describe(expected);
}

// The status window's lines, for a failure's message.
QString statusText(MainWindow &w)
{
    QStringList lines;
    for (int i = 0; i < w.statusList()->count(); ++i)
        lines << w.statusList()->item(i)->text();
    return lines.join("\n");
}

void discardUnsaved(MainWindow &w)
{
    if (w.document()->isModified())
        answerQuestion(QMessageBox::Discard);
}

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

template <typename T> const T *byId(const std::vector<T> &elements, const QString &id)
{
    for (const T &e : elements)
        if (QString::fromStdString(e.id) == id)
            return &e;
    return nullptr;
}

// Waits for the window's loads, then for one more to end after `start`.
bool appliedAfter(MainWindow &w, const std::function<bool()> &start)
{
    if (!QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000))
        return false;
    const int loads = loadsEnded(w);
    return start() &&
           QTest::qWaitFor([&] { return loadsEnded(w) > loads && w.loadsPending() == 0; }, 30000);
}

// A combo box's item chosen with the keys: to the top, then down to it.
bool choose(QComboBox *box, const QString &data)
{
    int index = box ? box->findData(data) : -1;
    if (box && index < 0)
        index = box->findText(data);
    if (index < 0)
        return false;
    box->setFocus();
    QTest::keyClick(box, Qt::Key_Home);
    for (int i = 0; i < index; ++i)
        QTest::keyClick(box, Qt::Key_Down);
    return box->currentIndex() == index;
}

// A dialog field set as a user does: a text field selected and typed over, a list's item
// picked with the keys. Returns what went wrong, or nothing.
QString setField(QWidget *dialog, const QString &attribute, const QString &value)
{
    auto *widget = dialog->findChild<QWidget *>(attribute);
    if (auto *line = qobject_cast<QLineEdit *>(widget)) {
        QTest::mouseClick(line, Qt::LeftButton);
        QTest::keyClick(line, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(line, value);
        return line->text() == value ? QString() : attribute + " reads " + line->text();
    }
    if (auto *box = qobject_cast<QComboBox *>(widget))
        return choose(box, value) ? QString() : attribute + " has no item " + value;
    return "no field " + attribute;
}

// One field of an element dialog: typed (`value`), or from markers through its From Marker…
// button (`markers`: one for a point, two for an axis) in "world" or "body" coordinates.
struct Field {
    QString attribute, value;
    QStringList markers = {};
    QString coordinates = {};
};

// Answers the marker chooser that a From Marker… button opens. Problems go to `errors`.
std::shared_ptr<bool> answerMarkerChoice(const Field &field, QStringList *errors)
{
    return whenModalNamed("MarkerChoiceDialog", [field, errors](QWidget *modal) {
        const QStringList boxes = field.markers.size() == 1
                                      ? QStringList{"Marker"}
                                      : QStringList{"FirstMarker", "SecondMarker"};
        for (int i = 0; i < boxes.size(); ++i)
            if (!choose(modal->findChild<QComboBox *>(boxes[i]), field.markers.value(i)))
                *errors << "cannot choose " + field.markers.value(i) + " for " + field.attribute;
        if (!choose(modal->findChild<QComboBox *>("Coordinates"), field.coordinates))
            *errors << "cannot choose " + field.coordinates + " coordinates";
        if (auto *box = modal->findChild<QDialogButtonBox *>())
            QTest::mouseClick(box->button(QDialogButtonBox::Ok), Qt::LeftButton);
        if (modal->isVisible()) {
            *errors << field.attribute + ": the marker chooser refused";
            static_cast<QDialog *>(modal)->reject();
        }
    });
}

// Model ▸ New Element ▸ New KIND… with its dialog filled in field by field, then OK; waits for
// the Apply. Returns what went wrong, or nothing.
QString newElement(MainWindow &w, const QString &kind, const QList<Field> &fields)
{
    QStringList errors;
    auto answered = whenModalNamed("ElementDialog", [fields, &errors](QWidget *modal) {
        for (const Field &f : fields) {
            if (f.markers.isEmpty()) {
                const QString problem = setField(modal, f.attribute, f.value);
                if (!problem.isEmpty())
                    errors << problem;
                continue;
            }
            auto *button = modal->findChild<QToolButton *>(f.attribute + "FromMarker");
            if (!button || !button->isEnabled()) {
                errors << "no From Marker button for " + f.attribute;
                continue;
            }
            auto chosen = answerMarkerChoice(f, &errors);
            QTest::mouseClick(button, Qt::LeftButton);
            if (!QTest::qWaitFor([&] { return *chosen; }, 20000))
                errors << "no marker chooser for " + f.attribute;
        }
        if (auto *box = modal->findChild<QDialogButtonBox *>())
            QTest::mouseClick(box->button(QDialogButtonBox::Ok), Qt::LeftButton);
        if (modal->isVisible()) {
            if (auto *dialog = qobject_cast<ElementDialog *>(modal))
                errors << "refused: " + dialog->problems().join("; ");
            static_cast<QDialog *>(modal)->reject();
        }
    });
    const bool applied = appliedAfter(w, [&] { return trigger(w, "New " + kind + "…"); });
    if (!*answered)
        return "no dialog for New " + kind + "…";
    if (!errors.isEmpty())
        return kind + ": " + errors.join("; ");
    return applied ? QString() : kind + ": not applied";
}

// A MinettiAlexander muscle between two markers, in its bodies' coordinates, and its driver:
// full activation for the first 0.1 s of each 0.2 s cycle.
QString newMuscleAndDriver(MainWindow &w, const QString &id, const QString &originBody,
                           const QString &insertionBody)
{
    QString problem = newElement(w, "MUSCLE",
                                 {{"Type", "MinettiAlexander"},
                                  {"Strap", "TwoPoint"},
                                  {"ID", id},
                                  {"OriginBodyID", originBody},
                                  {"Origin", {}, {id + "Origin"}, "body"},
                                  {"InsertionBodyID", insertionBody},
                                  {"Insertion", {}, {id + "Insertion"}, "body"},
                                  {"PCA", "0.001"},
                                  {"FibreLength", "0.1"},
                                  {"ForcePerUnitArea", "300000"},
                                  {"VMaxFactor", "8.4"},
                                  {"ActivationK", "0.17"}});
    if (!problem.isEmpty())
        return problem;
    return newElement(w, "DRIVER",
                      {{"Type", "Cyclic"},
                       {"ID", id + "Driver"},
                       {"TargetID", id},
                       {"DurationValuePairs", "0.1 1 0.1 0"}});
}

} // namespace

class TestWorkedExample : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;
    QString m_pictures;

    // The window's picture, when pictures are asked for: the model framed from in front and to
    // the right, a little above, so that both legs and the muscles show.
    void picture(const QString &name)
    {
        MainWindow &w = *m_window;
        Viewport *v = w.viewport();
        render::Camera camera = v->camera();
        camera.azimuthDegrees = 35;
        camera.elevationDegrees = 12;
        camera.fieldOfViewDegrees = 30;
        v->setCamera(camera);
        QVERIFY(trigger(w, "Frame the Model"));
        const int drawn = v->framesDrawn();
        v->update();
        QVERIFY(QTest::qWaitFor([&] { return v->framesDrawn() > drawn; }, 10000));
        QTest::qWait(200);
        if (m_pictures.isEmpty())
            return;
        QVERIFY(QDir().mkpath(m_pictures));
        const QString path = QDir(m_pictures).filePath(name);
        // A palette of 256 colours keeps each picture near 100 KB.
        const QImage image =
            w.grab().toImage().convertToFormat(QImage::Format_Indexed8, Qt::ThresholdDither);
        QVERIFY2(image.save(path, "PNG", 0), qPrintable(path));
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_pictures = qEnvironmentVariable("GAITSYM_WORKED_EXAMPLE_PICTURES");
        m_window = std::make_unique<MainWindow>();
        m_window->resize(1280, 800);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        // The world's axes would stand through the pelvis: View ▸ World Axes hides them.
        QAction *axes = findAction(*m_window, "World Axes");
        QVERIFY(axes);
        if (axes->isChecked())
            axes->trigger();
        QVERIFY(!axes->isChecked());
    }

    void cleanupTestCase()
    {
        if (m_window && m_window->document()->isModified())
            answerQuestion(QMessageBox::Discard);
        m_window.reset();
    }

    // Step 1. File ▸ New from Geometry… with the three meshes, at 1000 kg/m³ written as the
    // Density attribute: one body each, named after its file, with the mass of its box.
    void meshesBecomeBodiesWithTheirBoxesMasses()
    {
        MainWindow &w = *m_window;
        QStringList files;
        for (const Box &b : kBoxes)
            files << kBiped + "/" + b.body + ".obj";
        discardUnsaved(w);
        const FileNamePrompts real = fileNamePrompts();
        fileNamePrompts().openFileNames = [files](QWidget *, const QString &, const QString &,
                                                  const QString &) { return files; };
        auto answered = answerMeshImport(kDensity, "DensityAttribute");
        const bool applied = appliedAfter(w, [&] { return trigger(w, "New from Geometry…"); });
        fileNamePrompts() = real;
        QVERIFY(*answered);
        QVERIFY(applied);
        QVERIFY2(w.modelInfo().bodies.size() == 3, qPrintable(statusText(w)));
        QCOMPARE(w.modelInfo().bodies, QStringList({"LeftShank", "LeftThigh", "Pelvis"}));
        QVERIFY(w.document()->path().endsWith("/Pelvis.xml"));

        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        for (const Box &b : kBoxes) {
            const BodyDescription *body = byId(model.bodies, b.body);
            QVERIFY2(body, b.body);
            // Mass = density × the box's volume: 6 kg, 2.432 kg, 1.368 kg, to the single
            // precision that the mesh reader keeps vertices in (the pelvis: 5.99999818 kg).
            const double mass = kDensity * b.size.prod();
            QVERIFY2(
                std::abs(body->mass - mass) < 1e-5 * mass,
                qPrintable(QString("%1: %2 kg, not %3").arg(b.body).arg(body->mass).arg(mass)));
            QCOMPARE(attributeOf(w, "BODY", b.body, "Density"), QString("1000"));
            // The body is at its box's centre, the mesh where its file has it.
            const QString wrong =
                offBy(QString(b.body) + "'s position", body->position, b.centre, kMeshTolerance);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        }
        // Nothing touches the floor yet.
        QVERIFY2(statusText(w).contains("[no-contacts]"), qPrintable(statusText(w)));
        picture("worked-1-meshes.png");
    }

    // Step 2. Model ▸ Import Markers from CSV… with markers.csv: nine markers, on their bodies,
    // at the file's world points.
    void markersComeFromTheCsvFile()
    {
        MainWindow &w = *m_window;
        const QString csv = kBiped + "/markers.csv";
        const FileNamePrompts real = fileNamePrompts();
        fileNamePrompts().openFileName = [csv](QWidget *, const QString &, const QString &,
                                               const QString &) { return csv; };
        const bool applied =
            appliedAfter(w, [&] { return trigger(w, "Import Markers from CSV…"); });
        fileNamePrompts() = real;
        QVERIFY(applied);
        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        QCOMPARE(model.markers.size(), std::size(kMarkers));
        for (const Marker &m : kMarkers) {
            const MarkerDescription *marker = byId(model.markers, m.id);
            QVERIFY2(marker, m.id);
            QCOMPARE(QString::fromStdString(marker->bodyID), QString(m.body));
            const QString wrong = offBy(m.id, marker->worldPosition, m.world, kMeshTolerance);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        }
        // Written in the body's coordinates: the knee centre is 0.2 m above the shank's centre.
        QVERIFY2(attributeOf(w, "MARKER", "LeftKneeCentre", "Position").startsWith("LeftShank "),
                 qPrintable(attributeOf(w, "MARKER", "LeftKneeCentre", "Position")));
        picture("worked-2-markers.png");
    }

    // Step 3. The left hip and knee as hinges anchored at the marked joint centres with their
    // axes from the centre to the lateral marker, a hip and a knee extensor between their
    // attachment markers with a driver each, and a sphere under the shank.
    void jointsMusclesAndFootFromTheMarkers()
    {
        MainWindow &w = *m_window;
        QString problem =
            newElement(w, "JOINT",
                       {{"Type", "Hinge"},
                        {"ID", "LeftHip"},
                        {"Body1ID", "Pelvis"},
                        {"Body2ID", "LeftThigh"},
                        {"HingeAnchor", {}, {"LeftHipCentre"}, "world"},
                        {"HingeAxis", {}, {"LeftHipCentre", "LeftHipLateral"}, "world"},
                        {"ParamLoStop", "-1"},
                        {"ParamHiStop", "1"}});
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        problem = newElement(w, "JOINT",
                             {{"Type", "Hinge"},
                              {"ID", "LeftKnee"},
                              {"Body1ID", "LeftThigh"},
                              {"Body2ID", "LeftShank"},
                              {"HingeAnchor", {}, {"LeftKneeCentre"}, "world"},
                              {"HingeAxis", {}, {"LeftKneeCentre", "LeftKneeLateral"}, "world"},
                              {"ParamLoStop", "-0.1"},
                              {"ParamHiStop", "2"}});
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        problem = newMuscleAndDriver(w, "LeftHipExtensor", "Pelvis", "LeftThigh");
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        problem = newMuscleAndDriver(w, "LeftKneeExtensor", "LeftThigh", "LeftShank");
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        problem = newElement(w, "GEOM",
                             {{"Type", "Sphere"},
                              {"ID", "LeftFoot"},
                              {"BodyID", "LeftShank"},
                              {"Position", {}, {"LeftFootCentre"}, "body"},
                              {"Quaternion", "1 0 0 0"},
                              {"Radius", "0.04"},
                              {"Mu", "1"},
                              {"ContactSoftERP", "0.2"},
                              {"ContactSoftCFM", "1e-8"}});
        QVERIFY2(problem.isEmpty(), qPrintable(problem));

        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        // The anchors are the markers' points, the axes world +Y.
        struct {
            const char *joint, *marker;
        } const anchors[] = {{"LeftHip", "LeftHipCentre"}, {"LeftKnee", "LeftKneeCentre"}};
        for (const auto &[joint, marker] : anchors) {
            const JointDescription *j = byId(model.joints, joint);
            QVERIFY2(j, joint);
            QString wrong = offBy(QString(joint) + "'s anchor", j->anchor,
                                  byId(model.markers, marker)->worldPosition, 1e-12);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
            wrong = offBy(QString(joint) + "'s axis", j->axis, Eigen::Vector3d::UnitY(), 1e-12);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        }
        QCOMPARE(attributeOf(w, "JOINT", "LeftHip", "HingeAnchor"), QString("0 0.1 0.85"));
        // The muscles' ends are the markers' points, written in their bodies' coordinates.
        for (const char *muscle : {"LeftHipExtensor", "LeftKneeExtensor"}) {
            const MuscleDescription *m = byId(model.muscles, muscle);
            QVERIFY2(m, muscle);
            const QString id(muscle);
            QString wrong = offBy(id + "'s origin", m->strap.origin.world,
                                  byId(model.markers, id + "Origin")->worldPosition, 1e-12);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
            wrong = offBy(id + "'s insertion", m->strap.insertion.world,
                          byId(model.markers, id + "Insertion")->worldPosition, 1e-12);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
            QVERIFY(byId(model.drivers, id + "Driver"));
        }
        QVERIFY2(
            attributeOf(w, "MUSCLE", "LeftHipExtensor", "Origin").startsWith("Pelvis -0.1 0.1 "),
            qPrintable(attributeOf(w, "MUSCLE", "LeftHipExtensor", "Origin")));
        const GeomDescription *foot = byId(model.geoms, "LeftFoot");
        QVERIFY(foot);
        QVERIFY2(attributeOf(w, "GEOM", "LeftFoot", "Position").startsWith("LeftShank "),
                 qPrintable(attributeOf(w, "GEOM", "LeftFoot", "Position")));
        // With a foot on the floor the no-contacts warning of step 1 has gone.
        QVERIFY2(statusText(w).contains("3 bodies, 0 warning(s)"), qPrintable(statusText(w)));
        picture("worked-3-left-side.png");
    }

    // Step 4. Model ▸ Mirror Every Left Element… with Left, Right and y, drivers too: every
    // right element is its left one with y negated, and weighs the same.
    void mirroringMakesTheRightSide()
    {
        MainWindow &w = *m_window;
        QStringList seen;
        auto answered = whenModalNamed("MirrorDialog", [&seen](QWidget *modal) {
            auto *left = modal->findChild<QLineEdit *>("Left");
            auto *right = modal->findChild<QLineEdit *>("Right");
            auto *axis = modal->findChild<QComboBox *>("Axis");
            if (left && right && axis)
                seen = {left->text(), right->text(), axis->currentText()};
            if (auto *drivers = modal->findChild<QCheckBox *>("MirrorDrivers");
                drivers && !drivers->isChecked()) {
                drivers->setFocus();
                QTest::keyClick(drivers, Qt::Key_Space);
            }
            if (auto *buttons = modal->findChild<QDialogButtonBox *>())
                QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
            if (modal->isVisible())
                static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(appliedAfter(w, [&] { return trigger(w, "Mirror Every Left Element…"); }));
        QVERIFY(*answered);
        QCOMPARE(seen, QStringList({"Left", "Right", "y"}));
        // 2 bodies, 9 markers, 2 joints, 1 geom, 2 muscles, 2 drivers: one undo step.
        QVERIFY(findAction(w, "Undo Mirror 18 Elements"));

        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        QCOMPARE(model.bodies.size(), size_t(5));
        QCOMPARE(model.markers.size(), 2 * std::size(kMarkers));
        QCOMPARE(model.joints.size(), size_t(4));
        QCOMPARE(model.muscles.size(), size_t(4));
        QCOMPARE(model.drivers.size(), size_t(4));
        QCOMPARE(model.geoms.size(), size_t(2));
        auto right = [](const std::string &left) {
            return QString::fromStdString(left).replace("Left", "Right");
        };
        for (const BodyDescription &b : model.bodies) {
            if (b.id.find("Left") == std::string::npos)
                continue;
            const BodyDescription *r = byId(model.bodies, right(b.id));
            QVERIFY2(r, qPrintable(right(b.id)));
            QVERIFY2(
                std::abs(r->mass - b.mass) < 1e-9 * b.mass,
                qPrintable(QString("%1: %2 kg, %3 kg").arg(right(b.id)).arg(r->mass).arg(b.mass)));
            const QString wrong =
                offBy(right(b.id) + "'s position", r->position, mirrored(b.position), 1e-12);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        }
        for (const Marker &m : kMarkers) {
            const MarkerDescription *l = byId(model.markers, m.id);
            const MarkerDescription *r = byId(model.markers, right(m.id));
            QVERIFY2(l && r, qPrintable(right(m.id)));
            const QString wrong =
                offBy(right(m.id), r->worldPosition, mirrored(l->worldPosition), 1e-12);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        }
        for (const char *joint : {"LeftHip", "LeftKnee"}) {
            const JointDescription *l = byId(model.joints, joint);
            const JointDescription *r = byId(model.joints, right(joint));
            QVERIFY2(l && r, joint);
            const QString wrong =
                offBy(right(joint) + "'s anchor", r->anchor, mirrored(l->anchor), 1e-12);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        }
        for (const char *muscle : {"LeftHipExtensor", "LeftKneeExtensor"}) {
            const MuscleDescription *l = byId(model.muscles, muscle);
            const MuscleDescription *r = byId(model.muscles, right(muscle));
            QVERIFY2(l && r, muscle);
            QString wrong = offBy(right(muscle) + "'s origin", r->strap.origin.world,
                                  mirrored(l->strap.origin.world), 1e-12);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
            wrong = offBy(right(muscle) + "'s insertion", r->strap.insertion.world,
                          mirrored(l->strap.insertion.world), 1e-12);
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        }
        QCOMPARE(attributeOf(w, "JOINT", "RightHip", "HingeAnchor"), QString("0 -0.1 0.85"));
        QCOMPARE(attributeOf(w, "JOINT", "RightHip", "Body1ID"), QString("Pelvis"));
        QCOMPARE(attributeOf(w, "JOINT", "RightHip", "Body2ID"), QString("RightThigh"));
        // No RightThigh.obj: the left mesh, drawn mirrored.
        QVERIFY(attributeOf(w, "BODY", "RightThigh", "GraphicFile").endsWith("LeftThigh.obj"));
        QCOMPARE(attributeOf(w, "BODY", "RightThigh", "Scale"), QString("1 -1 1"));
        // The right drivers half a cycle later.
        QCOMPARE(attributeOf(w, "DRIVER", "RightHipExtensorDriver", "TargetID"),
                 QString("RightHipExtensor"));
        QCOMPARE(attributeOf(w, "DRIVER", "RightHipExtensorDriver", "PhaseDelay"), QString("0.5"));
        // A reflection turns the other way: the right knee's axis is −Y, its stops [−2, 0.1].
        QCOMPARE(attributeOf(w, "JOINT", "RightKnee", "HingeAxis"), QString("0 -1 0"));
        QCOMPARE(attributeOf(w, "JOINT", "RightKnee", "ParamLoStop"), QString("-2"));
        QCOMPARE(attributeOf(w, "JOINT", "RightKnee", "ParamHiStop"), QString("0.1"));
        QCOMPARE(w.modelInfo().bodies.size(), qsizetype(5));
        picture("worked-4-mirrored.png");
    }

    // Step 5. Simulation ▸ Time Limit… 0.5 s, Restart, Run: the run ends at the time limit after
    // 5001 steps, without a numerical failure, every quantity finite and the pelvis down to
    // 0.465 m; File ▸ Save As… writes a file that loads without errors and runs as far.
    void theModelRunsAndIsSaved()
    {
        MainWindow &w = *m_window;
        QVERIFY(setTimeLimit(w, kRunTime));
        QVERIFY(appliedAfter(w, [&] { return trigger(w, "Restart"); }));
        // The Plot dock shows the pelvis's height as it runs.
        QVERIFY(choose(w.plotDock()->quantityBox(), "Pelvis Z (m)"));
        QVERIFY(trigger(w, "Run"));
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().ended; }, 120000));
        const RunStatus status = w.lastStatus();
        QCOMPARE(status.endReason, QString("time limit"));
        QCOMPARE(status.steps, kRunSteps);
        for (qsizetype i = 0; i < status.quantities.size(); ++i)
            QVERIFY2(std::isfinite(status.quantities[i]),
                     qPrintable(w.modelInfo().quantities.value(i)));
        const qsizetype pelvisZ = w.modelInfo().quantities.indexOf("Pelvis Z (m)");
        QVERIFY(pelvisZ >= 0);
        // The drivers are not tuned: the knees fold and the pelvis comes down from 0.9 m, but
        // the legs keep it off the floor, at 0.465 m (docs/gui.md quotes it).
        QVERIFY2(std::abs(status.quantities[pelvisZ] - 0.465) < 0.001,
                 qPrintable(QString::number(status.quantities[pelvisZ])));
        picture("worked-5-running.png");

        const QString saved = m_dir.filePath("biped.xml");
        const FileNamePrompts real = fileNamePrompts();
        fileNamePrompts().saveFileName = [saved](QWidget *, const QString &, const QString &,
                                                 const QString &) { return saved; };
        QVERIFY(trigger(w, "Save As…"));
        fileNamePrompts() = real;
        QVERIFY(QFileInfo::exists(saved));
        QVERIFY(!w.document()->isModified());
        const ModelDescription model = parseModelFile(saved.toStdString(), ParseOptions());
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        Simulation sim(model, SimulationOptions());
        for (long long i = 0; i < kRunSteps; ++i) {
            sim.step();
            QVERIFY2(!sim.testForCatastrophe(),
                     qPrintable(QString::fromStdString(sim.endReason())));
        }
    }
};

int runWorkedExampleTests(int argc, char **argv)
{
    TestWorkedExample test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_workedexample.moc"
