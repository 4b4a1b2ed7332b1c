// SPDX-License-Identifier: GPL-3.0-or-later
// Markers in the window (app/gui/construction/Markers): made at the 3D cursor and moved to it,
// listed in the Elements tree, edited by numbers, read from and written to marker files, and
// taken into the joint and muscle dialogs' points and axes; driven as a user drives them, the
// numbers checked against the body poses worked by hand.
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "construction/Markers.h"
#include "editing/ElementDialog.h"
#include "editing/ElementTree.h"

#include "Camera.h"
#include "config/ModelDescription.h"
#include "config/ModelReferences.h"
#include "config/StringGrammar.h"
#include "config/XmlReader.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTextCursor>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>

#include <Eigen/Geometry>

#include <cmath>

using namespace gaitsym;
using namespace gaitsym::gui;
using namespace gaitsym::gui::test;

namespace {

// Thigh: at (0.1, 0.2, 0.8), turned 30° about x. Shank: at (1, 2, 3), turned 90° about z, so
// that its frame takes a world offset (a, b, c) to (b, −a, c). No gravity: nothing moves.
const Eigen::Vector3d kThighPosition(0.1, 0.2, 0.8);
const Eigen::Quaterniond kThighOrientation(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitX()));
const Eigen::Vector3d kShankPosition(1, 2, 3);

const char *const kHead = R"xml(<?xml version="1.0"?>
<GAITSYMODE>
  <IOCONTROL OldStyleInputs="false"/>
  <GLOBAL GravityVector="0 0 0" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10"
          ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false"
          BMR="0" TimeLimit="0" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
          DistanceTravelledBodyID="Thigh" FitnessType="DistanceTravelled"/>
  <BODY ID="Thigh" Mass="2" MOI="0.02 0.02 0.005 0 0 0" Position="0.1 0.2 0.8"
        Quaternion="30d 1 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
  <BODY ID="Shank" Mass="1" MOI="0.01 0.01 0.002 0 0 0" Position="1 2 3"
        Quaternion="90d 0 0 1" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)xml";

const char *const kMarkerLines = R"xml(  <MARKER ID="Hip" BodyID="Thigh" Position="Thigh 0 0 0.2"/>
  <MARKER ID="KneeTop" BodyID="Thigh" Position="0.3 -0.1 0.55"/>
  <MARKER ID="Ankle" BodyID="Shank" Position="Shank 0.1 0.02 -0.3" Quaternion="1 0 0 0"/>
  <MARKER ID="Fixed" BodyID="World" Position="0.5 0.5 0"/>
)xml";

const char *const kTail = "</GAITSYMODE>\n";

// The model with its four markers, or without any (a fresh model to import into); with
// OldStyleInputs, GaitSym 2014's default, joint anchors and axes are plain numbers in Body1's
// frame.
QString writeModel(const QTemporaryDir &dir, bool withMarkers, const QString &name,
                   bool oldStyle = false)
{
    const QString path = dir.filePath(name);
    QByteArray text = kHead;
    if (oldStyle)
        text.replace("OldStyleInputs=\"false\"", "OldStyleInputs=\"true\"");
    if (withMarkers)
        text += kMarkerLines;
    text += kTail;
    return writeFile(path, text) ? path : QString();
}

void discardUnsaved(MainWindow &w)
{
    if (w.document()->isModified())
        answerQuestion(QMessageBox::Discard);
}

bool open(MainWindow &w, const QString &path)
{
    if (!QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000))
        return false;
    discardUnsaved(w);
    return openAndWait(w, path);
}

ModelDescription parsedText(MainWindow &w)
{
    return parseModelText(w.editor()->toPlainText().toStdString(),
                          w.document()->path().toStdString(), ParseOptions());
}

const MarkerDescription *markerOf(const ModelDescription &model, const QString &id)
{
    for (const MarkerDescription &m : model.markers)
        if (QString::fromStdString(m.id) == id)
            return &m;
    return nullptr;
}

QString errorsOf(const ModelDescription &model)
{
    QStringList errors;
    for (const Diagnostic &d : model.diagnostics.items())
        if (d.severity == Severity::Error)
            errors << QString::fromStdString(d.message);
    return errors.join("; ");
}

// "Thigh 0.1 0 0.2": the body ("" for plain numbers) and the three numbers; false unless it is
// of that form.
bool splitPoint(const QString &text, QString &body, Eigen::Vector3d &v)
{
    std::vector<std::string> tokens = tokenize(text.toStdString());
    body.clear();
    if (tokens.size() == 4) {
        body = QString::fromStdString(tokens[0]);
        tokens.erase(tokens.begin());
    }
    if (tokens.size() != 3)
        return false;
    for (int i = 0; i < 3; ++i) {
        const auto x = parseNumber(tokens[size_t(i)]);
        if (!x)
            return false;
        v[i] = *x;
    }
    return true;
}

QString describe(const Eigen::Vector3d &v)
{
    return QString("(%1, %2, %3)")
        .arg(v.x(), 0, 'g', 17)
        .arg(v.y(), 0, 'g', 17)
        .arg(v.z(), 0, 'g', 17);
}

// Whether a is b within `tolerance` in every coordinate (the message says how far they are).
bool near(const Eigen::Vector3d &a, const Eigen::Vector3d &b, QString *message,
          double tolerance = 1e-12)
{
    const double off = (a - b).cwiseAbs().maxCoeff();
    if (message)
        *message = describe(a) + " against " + describe(b) + QString(", off by %1").arg(off);
    return off <= tolerance;
}

// The tree's element of that kind and ID clicked, as a user does.
bool selectInTree(MainWindow &w, const QString &kind, const QString &id)
{
    ElementTree *elements = w.elementTree();
    QTest::qWait(ElementTree::kDebounceMilliseconds + 100);
    QTreeWidget *tree = elements->tree();
    for (QTreeWidgetItemIterator it(tree); *it; ++it) {
        QTreeWidgetItem *item = *it;
        QTreeWidgetItem *top = item;
        while (top->parent())
            top = top->parent();
        if (item->childCount() > 0 || item->text(0) != id || !top->text(0).startsWith(kind + " ("))
            continue;
        for (QTreeWidgetItem *p = item->parent(); p; p = p->parent())
            p->setExpanded(true);
        tree->scrollToItem(item);
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {},
                          tree->visualItemRect(item).center());
        const auto selected = elements->selectedElement();
        return selected && selected->kind == kind && selected->id == id;
    }
    return false;
}

// Export Markers to CSV… answered: the coordinates (Yes: body, No: world), then the file name.
// Returns what went wrong, or nothing.
QString exportThroughMenu(MainWindow &w, const QString &path, MarkerFrame frame)
{
    const FileNamePrompts real = fileNamePrompts();
    fileNamePrompts().saveFileName = [path](QWidget *, const QString &, const QString &,
                                            const QString &) { return path; };
    auto asked = answerQuestion(frame == MarkerFrame::Body ? QMessageBox::Yes : QMessageBox::No);
    const bool triggered = trigger(w, "Export Markers to CSV…");
    fileNamePrompts() = real;
    if (!triggered)
        return "no Export Markers to CSV… action";
    if (!*asked)
        return "no question of the coordinates";
    return QFile::exists(path) ? QString() : path + " was not written";
}

// Import Markers from CSV… answered with the file; `told` gets a warning's text (answered OK),
// when there is one. Waits for the Apply when the text changed.
QString importThroughMenu(MainWindow &w, const QString &path, QString *told = nullptr)
{
    if (!QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000))
        return "earlier loads pending";
    const FileNamePrompts real = fileNamePrompts();
    fileNamePrompts().openFileName = [path](QWidget *, const QString &, const QString &,
                                            const QString &) { return path; };
    std::shared_ptr<bool> warned;
    if (told)
        warned = answerQuestion(QMessageBox::Ok, told);
    const QString before = w.editor()->toPlainText();
    const int loads = loadsEnded(w);
    const bool triggered = trigger(w, "Import Markers from CSV…");
    fileNamePrompts() = real;
    if (!triggered)
        return "no Import Markers from CSV… action";
    if (told && !*warned)
        return "no warning";
    if (w.editor()->toPlainText() != before &&
        !QTest::qWaitFor([&] { return w.loadsPending() == 0 && loadsEnded(w) > loads; }, 30000))
        return "not applied";
    return {};
}

// A combo box's item chosen as a user does with the keys: to the top, then down to it.
bool choose(QComboBox *box, const QString &data)
{
    const int index = box ? box->findData(data) : -1;
    if (index < 0)
        return false;
    box->setFocus();
    QTest::keyClick(box, Qt::Key_Home);
    for (int i = 0; i < index; ++i)
        QTest::keyClick(box, Qt::Key_Down);
    return box->currentIndex() == index;
}

// The next marker chooser answered: the markers (one for a point, two for an axis) and the
// coordinates ("world" or "body"), then OK. Problems go to `errors`.
std::shared_ptr<bool> answerMarkerChoice(const QStringList &markers, const QString &coordinates,
                                         QStringList *errors)
{
    return whenModalNamed("MarkerChoiceDialog", [=](QWidget *modal) {
        const QStringList boxes = markers.size() == 1 ? QStringList{"Marker"}
                                                      : QStringList{"FirstMarker", "SecondMarker"};
        for (int i = 0; i < boxes.size(); ++i)
            if (!choose(modal->findChild<QComboBox *>(boxes[i]), markers.value(i)))
                *errors << "cannot choose " + markers.value(i) + " in " + boxes[i];
        if (!choose(modal->findChild<QComboBox *>("Coordinates"), coordinates))
            *errors << "cannot choose " + coordinates + " coordinates";
        if (auto *box = modal->findChild<QDialogButtonBox *>())
            QTest::mouseClick(box->button(QDialogButtonBox::Ok), Qt::LeftButton);
        if (modal->isVisible()) {
            if (auto *problem = modal->findChild<QLabel *>("MarkerChoiceProblem"))
                *errors << "refused: " + problem->text();
            static_cast<QDialog *>(modal)->reject();
        }
    });
}

// In an open element dialog: the field's From Marker… button clicked and its chooser answered;
// the field's text after it.
QString fieldFromMarkers(QWidget *dialog, const QString &attribute, const QStringList &markers,
                         const QString &coordinates, QStringList *errors)
{
    auto *button = dialog->findChild<QToolButton *>(attribute + "FromMarker");
    auto *line = dialog->findChild<QLineEdit *>(attribute);
    if (!button || !line || !button->isEnabled()) {
        *errors << "no enabled From Marker button for " + attribute;
        return {};
    }
    auto answered = answerMarkerChoice(markers, coordinates, errors);
    QTest::mouseClick(button, Qt::LeftButton);
    if (!QTest::qWaitFor([&] { return *answered; }, 20000))
        *errors << "no marker chooser for " + attribute;
    return line->text();
}

} // namespace

class TestMarkers : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;
    QString m_model, m_fresh;

    // The cursor put on a body by a Shift + click on its centre (its placeholder box), the
    // camera looking at it from the side.
    bool shiftClickBody(const Eigen::Vector3d &centre, const QString &body)
    {
        Viewport *v = m_window->viewport();
        if (!QTest::qWaitFor(
                [&] {
                    const auto s = v->currentScene();
                    return s && s->bodies.size() == 2;
                },
                10000))
            return false;
        render::Camera camera;
        render::setRightView(camera);
        camera.target = centre;
        camera.distance = 1.5;
        camera.fieldOfViewDegrees = 30;
        camera.nearClip = 0.01;
        camera.farClip = 100;
        v->setCamera(camera);
        QTest::qWait(50);
        const double ratio = v->devicePixelRatioF();
        const int width = int(std::lround(v->width() * ratio));
        const int height = int(std::lround(v->height() * ratio));
        const Eigen::Vector2d device = camera.project(centre, width, height);
        const QPoint click(int(std::floor(device.x() / ratio)),
                           int(std::floor(device.y() / ratio)));
        QTest::mouseClick(v, Qt::LeftButton, Qt::ShiftModifier, click);
        return v->cursorPosition() && v->cursorBody() == body;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_model = writeModel(m_dir, true, "markers.xml");
        m_fresh = writeModel(m_dir, false, "fresh.xml");
        QVERIFY(!m_model.isEmpty() && !m_fresh.isEmpty());
        m_window = std::make_unique<MainWindow>();
        m_window->resize(1200, 800);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    }

    void cleanupTestCase()
    {
        discardUnsaved(*m_window);
        m_window.reset();
    }

    // The test model reads as worked out by hand: the world-form marker is where it says, the
    // body-form ones where their bodies put them.
    void theTestModelIsAsWorkedByHand()
    {
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_model));
        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        QString message;
        const MarkerDescription *hip = markerOf(model, "Hip");
        QVERIFY(hip);
        QVERIFY2(near(hip->worldPosition,
                      kThighPosition + kThighOrientation * Eigen::Vector3d(0, 0, 0.2), &message),
                 qPrintable(message));
        const MarkerDescription *ankle = markerOf(model, "Ankle");
        QVERIFY(ankle);
        // Shank's local (0.1, 0.02, −0.3) is the world offset (−0.02, 0.1, −0.3).
        QVERIFY2(near(ankle->worldPosition, Eigen::Vector3d(0.98, 2.1, 2.7), &message),
                 qPrintable(message));
    }

    // The Elements dock lists the model's markers under MARKER, by ID.
    void theTreeListsTheMarkers()
    {
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_model));
        w.elementTree()->refresh();
        QTreeWidget *tree = w.elementTree()->tree();
        QTreeWidgetItem *group = nullptr;
        for (int i = 0; i < tree->topLevelItemCount(); ++i)
            if (tree->topLevelItem(i)->text(0).startsWith("MARKER ("))
                group = tree->topLevelItem(i);
        QVERIFY(group);
        QStringList ids;
        for (QTreeWidgetItemIterator it(tree); *it; ++it) {
            QTreeWidgetItem *top = *it;
            while (top->parent())
                top = top->parent();
            if (top == group && (*it)->childCount() == 0)
                ids << (*it)->text(0);
        }
        QCOMPARE(ids, (QStringList{"Hip", "KneeTop", "Ankle", "Fixed"}));
        QCOMPARE(w.elementTree()->count("MARKER"), 4);
        QVERIFY(selectInTree(w, "MARKER", "Ankle"));
    }

    // Shift + click on the thigh, then New Marker at Cursor: a marker on the thigh, in its
    // coordinates, at the cursor. Move Marker to Cursor then puts another marker there, on its
    // own body; each is one undo step.
    void markersAreMadeAtTheCursorAndMovedToIt()
    {
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_model));
        QVERIFY(shiftClickBody(kThighPosition, "Thigh"));
        const Eigen::Vector3d cursor = *w.viewport()->cursorPosition();
        // On the box's side that faces the eye (on −Y): it is on the thigh, a little in front.
        QVERIFY2((cursor - kThighPosition).norm() < 0.2, qPrintable(describe(cursor)));

        QVERIFY(trigger(w, "New Marker at Cursor"));
        QVERIFY(findAction(w, "Undo New MARKER Marker1 at Cursor"));
        QCOMPARE(attributeOf(w, "MARKER", "Marker1", "BodyID"), QString("Thigh"));
        QString body, message;
        Eigen::Vector3d local;
        QVERIFY(splitPoint(attributeOf(w, "MARKER", "Marker1", "Position"), body, local));
        QCOMPARE(body, QString("Thigh"));
        const Eigen::Vector3d expected = kThighOrientation.conjugate() * (cursor - kThighPosition);
        QVERIFY2(near(local, expected, &message), qPrintable(message));
        ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        QVERIFY(markerOf(model, "Marker1"));
        QVERIFY2(near(markerOf(model, "Marker1")->worldPosition, cursor, &message),
                 qPrintable(message));
        // It is selected in the tree.
        QTest::qWait(ElementTree::kDebounceMilliseconds + 100);
        const auto selected = w.elementTree()->selectedElement();
        QVERIFY(selected && selected->kind == "MARKER" && selected->id == "Marker1");

        // The shank's marker moved to the cursor on the thigh: it stays on the shank, its
        // orientation untouched.
        QVERIFY(QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000));
        QVERIFY(shiftClickBody(kThighPosition, "Thigh"));
        QVERIFY(selectInTree(w, "MARKER", "Ankle"));
        QVERIFY(trigger(w, "Move Marker to Cursor"));
        QVERIFY(findAction(w, "Undo Move MARKER Ankle to Cursor"));
        QCOMPARE(attributeOf(w, "MARKER", "Ankle", "BodyID"), QString("Shank"));
        QCOMPARE(attributeOf(w, "MARKER", "Ankle", "Quaternion"), QString("1 0 0 0"));
        QVERIFY(splitPoint(attributeOf(w, "MARKER", "Ankle", "Position"), body, local));
        QCOMPARE(body, QString("Shank"));
        // Into the shank's frame by hand: the world offset (a, b, c) is (b, −a, c) there.
        const Eigen::Vector3d offset = cursor - kShankPosition;
        QVERIFY2(near(local, Eigen::Vector3d(offset.y(), -offset.x(), offset.z()), &message),
                 qPrintable(message));
        model = parsedText(w);
        QVERIFY2(near(markerOf(model, "Ankle")->worldPosition, cursor, &message),
                 qPrintable(message));

        // Without a marker selected, nothing moves, and the user is told.
        QVERIFY(selectInTree(w, "BODY", "Shank"));
        const QString before = w.editor()->toPlainText();
        QString told;
        auto asked = answerQuestion(QMessageBox::Ok, &told);
        QVERIFY(trigger(w, "Move Marker to Cursor"));
        QVERIFY(*asked);
        QVERIFY2(told.contains("Select a MARKER"), qPrintable(told));
        QCOMPARE(w.editor()->toPlainText(), before);
    }

    // Moving by numbers is the marker's Edit Element… dialog.
    void aMarkerIsMovedByNumbersInItsDialog()
    {
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_model));
        QVERIFY(selectInTree(w, "MARKER", "Hip"));
        QString field;
        auto answered = whenModalNamed("ElementDialog", [&](QWidget *modal) {
            auto *line = modal->findChild<QLineEdit *>("Position");
            if (line) {
                field = line->text();
                QTest::mouseClick(line, Qt::LeftButton);
                QTest::keyClick(line, Qt::Key_A, Qt::ControlModifier);
                QTest::keyClicks(line, "Thigh 0.05 -0.01 0.3");
            }
            if (auto *box = modal->findChild<QDialogButtonBox *>())
                QTest::mouseClick(box->button(QDialogButtonBox::Ok), Qt::LeftButton);
            if (modal->isVisible())
                static_cast<QDialog *>(modal)->reject();
        });
        const int loads = loadsEnded(w);
        QVERIFY(trigger(w, "Edit Element…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        QCOMPARE(field, QString("Thigh 0 0 0.2"));
        QCOMPARE(attributeOf(w, "MARKER", "Hip", "Position"), QString("Thigh 0.05 -0.01 0.3"));
        QVERIFY(findAction(w, "Undo Edit MARKER Hip"));
        QVERIFY(QTest::qWaitFor([&] { return loadsEnded(w) > loads; }, 30000));
        const ModelDescription model = parsedText(w);
        QString message;
        QVERIFY2(near(markerOf(model, "Hip")->worldPosition,
                      kThighPosition + kThighOrientation * Eigen::Vector3d(0.05, -0.01, 0.3),
                      &message),
                 qPrintable(message));
    }

    // Exported, then imported into the model without markers: every marker is where it was,
    // on the same body, within 1e-12 m, in either coordinates; the file says what it should.
    void exportThenImportGivesTheSameMarkers_data()
    {
        QTest::addColumn<int>("frame");
        QTest::newRow("body") << int(MarkerFrame::Body);
        QTest::newRow("world") << int(MarkerFrame::World);
    }

    void exportThenImportGivesTheSameMarkers()
    {
        QFETCH(int, frame);
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_model));
        const ModelDescription original = parsedText(w);
        QCOMPARE(original.markers.size(), size_t(4));
        const QString csv =
            m_dir.filePath(frame == int(MarkerFrame::Body) ? "body.csv" : "world.csv");
        QFile::remove(csv);
        const QString exported = exportThroughMenu(w, csv, MarkerFrame(frame));
        QVERIFY2(exported.isEmpty(), qPrintable(exported));
        const QStringList lines = QString::fromUtf8(readFile(csv)).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 5);
        QCOMPARE(lines[0], QString("MarkerID,BodyID,Frame,X,Y,Z"));
        if (frame == int(MarkerFrame::Body)) {
            QCOMPARE(lines[1], QString("Hip,Thigh,body,0,0,0.2"));
            QCOMPARE(lines[3], QString("Ankle,Shank,body,0.1,0.02,-0.3"));
        } else {
            QCOMPARE(lines[2], QString("KneeTop,Thigh,world,0.3,-0.1,0.55"));
            QCOMPARE(lines[3], QString("Ankle,Shank,world,0.98,2.1,2.7"));
        }
        QCOMPARE(lines[4].section(',', 0, 1), QString("Fixed,World"));

        QVERIFY(open(w, m_fresh));
        QVERIFY(parsedText(w).markers.empty());
        const QString imported = importThroughMenu(w, csv);
        QVERIFY2(imported.isEmpty(), qPrintable(imported));
        QVERIFY(findAction(w, "Undo Import 4 Markers from " + QFileInfo(csv).fileName()));
        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        QCOMPARE(model.markers.size(), original.markers.size());
        for (size_t i = 0; i < original.markers.size(); ++i) {
            const MarkerDescription &before = original.markers[i];
            const MarkerDescription &after = model.markers[i];
            QCOMPARE(after.id, before.id);
            QCOMPARE(after.bodyID, before.bodyID);
            QString message;
            QVERIFY2(near(after.worldPosition, before.worldPosition, &message),
                     qPrintable(QString::fromStdString(before.id) + ": " + message));
        }
        // The loaded model has them too.
        QVERIFY(QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000));
        QVERIFY(w.viewport()->currentScene());

        // One step: Undo takes them all back.
        QVERIFY(trigger(w, "Undo Import 4 Markers from " + QFileInfo(csv).fileName()));
        QVERIFY(parsedText(w).markers.empty());
    }

    // Nothing to export, or a marker the parser cannot read: the user is told before any file
    // is asked for, and nothing is written.
    void exportRefusesWhatItCannotWrite()
    {
        MainWindow &w = *m_window;
        const QString csv = m_dir.filePath("refused.csv");
        QFile::remove(csv);
        QVERIFY(open(w, m_fresh));
        QString told;
        auto asked = answerQuestion(QMessageBox::Ok, &told);
        QVERIFY(trigger(w, "Export Markers to CSV…"));
        QVERIFY(*asked);
        QVERIFY2(told.contains("no markers"), qPrintable(told));

        // Hip's BodyID typed into "Thighx", a body the model does not have.
        QVERIFY(open(w, m_model));
        const QString text = w.editor()->toPlainText();
        const qsizetype at = text.indexOf("BodyID=\"Thigh\"", text.indexOf("ID=\"Hip\""));
        QVERIFY(at > 0);
        QTextCursor cursor = w.editor()->textCursor();
        cursor.setPosition(int(at + QString("BodyID=\"Thigh").size()));
        w.editor()->setTextCursor(cursor);
        w.editor()->setFocus();
        QTest::keyClicks(w.editor(), "x");
        QVERIFY(w.editor()->toPlainText().contains("BodyID=\"Thighx\""));
        asked = answerQuestion(QMessageBox::Ok, &told);
        QVERIFY(trigger(w, "Export Markers to CSV…"));
        QVERIFY(*asked);
        const int line = int(text.left(at).count('\n')) + 1;
        QVERIFY2(told.contains(QString("MARKER Hip (line %1) cannot be read").arg(line)) &&
                     told.contains("Thighx"),
                 qPrintable(told));
        QVERIFY(!QFile::exists(csv));
    }

    // A world-frame row on the turned and moved shank lands at the body coordinates worked by
    // hand; a body-frame row is written as it is.
    void aWorldRowLandsInItsBodysCoordinates()
    {
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_fresh));
        const QString csv = m_dir.filePath("rows.csv");
        QVERIFY(writeFile(csv, "MarkerID,BodyID,Frame,X,Y,Z\r\n"
                               "Knee,Shank,world,1.5,2.25,2\r\n"
                               "\r\n"
                               "Toe, Thigh ,BODY,0.1,0,-0.2\r\n"));
        const QString imported = importThroughMenu(w, csv);
        QVERIFY2(imported.isEmpty(), qPrintable(imported));
        QCOMPARE(attributeOf(w, "MARKER", "Knee", "BodyID"), QString("Shank"));
        QString body, message;
        Eigen::Vector3d local;
        QVERIFY(splitPoint(attributeOf(w, "MARKER", "Knee", "Position"), body, local));
        QCOMPARE(body, QString("Shank"));
        // The world offset from the shank (0.5, 0.25, −1) is (0.25, −0.5, −1) in its frame.
        QVERIFY2(near(local, Eigen::Vector3d(0.25, -0.5, -1), &message), qPrintable(message));
        QCOMPARE(attributeOf(w, "MARKER", "Toe", "Position"), QString("Thigh 0.1 0 -0.2"));
        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        QVERIFY2(
            near(markerOf(model, "Knee")->worldPosition, Eigen::Vector3d(1.5, 2.25, 2), &message),
            qPrintable(message));
        QVERIFY(findAction(w, "Undo Import 2 Markers from rows.csv"));
    }

    // A bad row: the message names the file, the line and the column, and nothing is imported.
    void aBadRowImportsNothing_data()
    {
        QTest::addColumn<QByteArray>("rows");
        QTest::addColumn<QString>("line");
        QTest::addColumn<QString>("column");
        const QByteArray good = "Good,Thigh,body,0,0,0\n";
        QTest::newRow("not a number") << good + "Bad,Thigh,body,0.1,abc,0\n"
                                      << ":3:"
                                      << "column Y";
        QTest::newRow("infinite") << good + "Bad,Thigh,world,0.1,0,inf\n"
                                  << ":3:"
                                  << "column Z";
        QTest::newRow("columns") << good + "Few,Thigh,body,0\n"
                                 << ":3:"
                                 << "expected 6 columns";
        QTest::newRow("unknown body") << good + "\nBad,Femur,body,0,0,0\n"
                                      << ":4:"
                                      << "column BodyID";
        QTest::newRow("frame") << good + "Bad,Thigh,local,0,0,0\n"
                               << ":3:"
                               << "column Frame";
        QTest::newRow("empty ID") << good + ",Thigh,body,0,0,0\n"
                                  << ":3:"
                                  << "column MarkerID";
        QTest::newRow("duplicate ID") << good + good << ":3:"
                                      << "column MarkerID";
        QTest::newRow("invalid ID") << "1st,Thigh,body,0,0,0\n" + good << ":2:"
                                    << "column MarkerID";
        QTest::newRow("a body's ID") << good + "Shank,Thigh,body,0,0,0\n"
                                     << ":3:"
                                     << "column MarkerID";
        QTest::newRow("header") << QByteArray() << ":1:"
                                << "column Frame";
        QTest::newRow("quote") << good + "\"Bad,Thigh,body,0,0,0\n"
                               << ":3:"
                               << "quote";
        QTest::newRow("long ID") << good + QByteArray(300, 'A') + ",Thigh,body,0,0,0\n"
                                 << ":3:"
                                 << "column MarkerID";
        QTest::newRow("huge fields")
            << QByteArray(100000, '7') + ",Thigh," + QByteArray(100000, 'b') + ",0,0," +
                   QByteArray(100000, 'z') + "\n"
            << ":2:"
            << "column Frame";
    }

    void aBadRowImportsNothing()
    {
        QFETCH(QByteArray, rows);
        QFETCH(QString, line);
        QFETCH(QString, column);
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_fresh));
        const QString csv = m_dir.filePath("bad.csv");
        const QByteArray header = QTest::currentDataTag() == QString("header")
                                      ? "MarkerID,BodyID,frame,X,Y,Z\nGood,Thigh,body,0,0,0\n"
                                      : "MarkerID,BodyID,Frame,X,Y,Z\n";
        QVERIFY(writeFile(csv, header + rows));
        const QString before = w.editor()->toPlainText();
        QString told;
        const QString imported = importThroughMenu(w, csv, &told);
        QVERIFY2(imported.isEmpty(), qPrintable(imported));
        QVERIFY2(told.contains("Nothing was imported"), qPrintable(told));
        QVERIFY2(told.contains(csv + line), qPrintable(told));
        QVERIFY2(told.contains(column), qPrintable(told));
        QVERIFY2(told.size() < 2000, qPrintable(told.left(2000))); // no field quoted whole
        QCOMPARE(w.editor()->toPlainText(), before);
        QVERIFY(!findAction(w, "Undo Import Marker Good from bad.csv"));
    }

    // Markers of IDs the model has are replaced only when the user says so: their body and
    // position from the file, their orientation kept; the others are added.
    void existingMarkersAreReplacedOnlyWhenAsked()
    {
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_model));
        const QString csv = m_dir.filePath("again.csv");
        QVERIFY(writeFile(csv, "MarkerID,BodyID,Frame,X,Y,Z\n"
                               "Ankle,Thigh,body,0.01,0.02,0.03\n"
                               "Heel,Shank,body,-0.05,0,-0.35\n"));
        const QString before = w.editor()->toPlainText();
        QString question;
        auto asked = answerQuestion(QMessageBox::Cancel, &question);
        QVERIFY(importThroughMenu(w, csv).isEmpty());
        QVERIFY(*asked);
        QVERIFY2(question.contains("Ankle"), qPrintable(question));
        QCOMPARE(w.editor()->toPlainText(), before);

        asked = answerQuestion(QMessageBox::Yes);
        QVERIFY(importThroughMenu(w, csv).isEmpty());
        QVERIFY(*asked);
        QCOMPARE(attributeOf(w, "MARKER", "Ankle", "BodyID"), QString("Thigh"));
        QCOMPARE(attributeOf(w, "MARKER", "Ankle", "Position"), QString("Thigh 0.01 0.02 0.03"));
        QCOMPARE(attributeOf(w, "MARKER", "Ankle", "Quaternion"), QString("1 0 0 0"));
        QCOMPARE(attributeOf(w, "MARKER", "Heel", "Position"), QString("Shank -0.05 0 -0.35"));
        const ModelDescription model = parsedText(w);
        QVERIFY2(!model.diagnostics.hasErrors(), qPrintable(errorsOf(model)));
        QCOMPARE(model.markers.size(), size_t(5));
    }

    // A new hinge's anchor from a marker is the marker's world position, in world or Body1's
    // coordinates; its axis from two markers is the unit direction from the first to the second.
    void aJointTakesItsAnchorAndAxisFromMarkers()
    {
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_model));
        const ModelDescription model = parsedText(w);
        const Eigen::Vector3d kneeTop = markerOf(model, "KneeTop")->worldPosition;
        const Eigen::Vector3d hip = markerOf(model, "Hip")->worldPosition;
        QStringList errors;
        QString worldAnchor, bodyAnchor, worldAxis, bodyAxis, body1;
        auto answered = whenModalNamed("ElementDialog", [&](QWidget *modal) {
            if (auto *type = modal->findChild<QComboBox *>("Type");
                type && type->currentText() != "Hinge")
                errors << "the new joint is a " + type->currentText();
            if (auto *b = modal->findChild<QComboBox *>("Body1ID"))
                body1 = b->currentData().toString();
            worldAnchor = fieldFromMarkers(modal, "HingeAnchor", {"KneeTop"}, "world", &errors);
            bodyAnchor = fieldFromMarkers(modal, "HingeAnchor", {"KneeTop"}, "body", &errors);
            worldAxis = fieldFromMarkers(modal, "HingeAxis", {"Hip", "KneeTop"}, "world", &errors);
            bodyAxis = fieldFromMarkers(modal, "HingeAxis", {"Hip", "KneeTop"}, "body", &errors);
            static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(trigger(w, "New JOINT…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 30000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join("\n")));
        QCOMPARE(body1, QString("Thigh"));
        QString body, message;
        Eigen::Vector3d v;
        QVERIFY2(splitPoint(worldAnchor, body, v) && body.isEmpty(), qPrintable(worldAnchor));
        QVERIFY2(near(v, kneeTop, &message), qPrintable(message));
        QVERIFY2(splitPoint(bodyAnchor, body, v) && body == "Thigh", qPrintable(bodyAnchor));
        QVERIFY2(near(kThighPosition + kThighOrientation * v, kneeTop, &message),
                 qPrintable(message));
        const Eigen::Vector3d direction = (kneeTop - hip).normalized();
        QVERIFY2(splitPoint(worldAxis, body, v) && body.isEmpty(), qPrintable(worldAxis));
        QVERIFY2(near(v, direction, &message), qPrintable(message));
        QVERIFY2(splitPoint(bodyAxis, body, v) && body == "Thigh", qPrintable(bodyAxis));
        QVERIFY2(near(kThighOrientation * v, direction, &message), qPrintable(message));
    }

    // Where OldStyleInputs is in force, GaitSym 2014 reads a hinge's anchor and axis as plain
    // numbers in Body1's frame: a marker's point and two markers' direction are written so.
    void oldStyleInputsGetBody1sCoordinates()
    {
        MainWindow &w = *m_window;
        const QString model = writeModel(m_dir, true, "old-style.xml", true);
        QVERIFY(open(w, model));
        const ModelDescription parsed = parsedText(w);
        const Eigen::Vector3d kneeTop = markerOf(parsed, "KneeTop")->worldPosition;
        const Eigen::Vector3d hip = markerOf(parsed, "Hip")->worldPosition;
        QStringList errors;
        QString anchor, axis;
        auto answered = whenModalNamed("ElementDialog", [&](QWidget *modal) {
            anchor = fieldFromMarkers(modal, "HingeAnchor", {"KneeTop"}, "world", &errors);
            axis = fieldFromMarkers(modal, "HingeAxis", {"Hip", "KneeTop"}, "world", &errors);
            static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(trigger(w, "New JOINT…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 30000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join("\n")));
        QString body, message;
        Eigen::Vector3d v;
        QVERIFY2(splitPoint(anchor, body, v) && body.isEmpty(), qPrintable(anchor));
        QVERIFY2(near(v, kThighOrientation.conjugate() * (kneeTop - kThighPosition), &message),
                 qPrintable(message));
        QVERIFY2(splitPoint(axis, body, v) && body.isEmpty(), qPrintable(axis));
        QVERIFY2(near(v, kThighOrientation.conjugate() * (kneeTop - hip).normalized(), &message),
                 qPrintable(message));
    }

    // Two markers at one point give no direction: the chooser says so and writes nothing.
    void anAxisNeedsTwoMarkersApart()
    {
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_model));
        QStringList errors;
        QString axis;
        auto answered = whenModalNamed("ElementDialog", [&](QWidget *modal) {
            axis = fieldFromMarkers(modal, "HingeAxis", {"Hip", "Hip"}, "world", &errors);
            static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(trigger(w, "New JOINT…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 30000));
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors[0].contains("refused") && errors[0].contains("same point"),
                 qPrintable(errors[0]));
        QVERIFY2(axis.isEmpty() || !axis.contains("nan"), qPrintable(axis));
    }

    // A new muscle's origin from a marker, in the origin body's coordinates, is the marker's
    // point; the insertion and an NPoint strap's via points have the button too.
    void aMuscleTakesItsOriginFromAMarker()
    {
        MainWindow &w = *m_window;
        QVERIFY(open(w, m_model));
        const ModelDescription model = parsedText(w);
        const Eigen::Vector3d ankle = markerOf(model, "Ankle")->worldPosition;
        QStringList errors;
        QString origin, originBody, insertion;
        bool buttons = false;
        auto answered = whenModalNamed("ElementDialog", [&](QWidget *modal) {
            if (auto *b = modal->findChild<QComboBox *>("OriginBodyID"))
                originBody = b->currentData().toString();
            origin = fieldFromMarkers(modal, "Origin", {"Hip"}, "body", &errors);
            insertion = fieldFromMarkers(modal, "Insertion", {"Ankle"}, "world", &errors);
            buttons = modal->findChild<QToolButton *>("InsertionFromMarker");
            static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(trigger(w, "New MUSCLE…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 30000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join("\n")));
        QVERIFY(buttons);
        QCOMPARE(originBody, QString("Thigh"));
        QString body, message;
        Eigen::Vector3d v;
        QVERIFY2(splitPoint(origin, body, v) && body == "Thigh", qPrintable(origin));
        QVERIFY2(near(v, Eigen::Vector3d(0, 0, 0.2), &message), qPrintable(message));
        QVERIFY2(splitPoint(insertion, body, v) && body.isEmpty(), qPrintable(insertion));
        QVERIFY2(near(v, ankle, &message), qPrintable(message));

        // NPoint: each via point can come from a marker.
        bool via = false;
        answered = whenModalNamed("ElementDialog", [&](QWidget *modal) {
            if (auto *strap = modal->findChild<QComboBox *>("Strap")) {
                strap->setFocus();
                const int index = strap->findText("NPoint");
                QTest::keyClick(strap, Qt::Key_Home);
                for (int i = 0; i < index; ++i)
                    QTest::keyClick(strap, Qt::Key_Down);
            }
            QTest::qWait(100);
            QString text = fieldFromMarkers(modal, "ViaPoint0", {"KneeTop"}, "world", &errors);
            Eigen::Vector3d p;
            QString b;
            QString m;
            via = splitPoint(text, b, p) && near(p, markerOf(model, "KneeTop")->worldPosition, &m);
            static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(trigger(w, "New MUSCLE…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 30000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join("\n")));
        QVERIFY(via);
    }
};

int runMarkerTests(int argc, char **argv)
{
    TestMarkers test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_markers.moc"
