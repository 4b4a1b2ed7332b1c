// SPDX-License-Identifier: GPL-3.0-or-later
// Model ▸ Mirror Selected Elements… and Mirror Every Left Element… (app/gui/construction/Mirror.h),
// driven as a user drives them: the dialog answered, the question before existing elements are
// replaced, one undo step, and IOCONTROL's strings written when the model has none.
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "editing/ElementTree.h"

#include "config/ModelDescription.h"
#include "config/ModelReferences.h"
#include "config/XmlReader.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>

using namespace gaitsym;
using namespace gaitsym::gui;
using namespace gaitsym::gui::test;

namespace {

// A trunk with one side: a thigh on a hip, a knee contact and a muscle, driven.
const char *const kOneSided = R"(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL IntegrationStepSize="1e-4" GravityVector="0 0 -9.81" ERP="0.2" CFM="1e-10" ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false" BMR="0" TimeLimit="1" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0" FitnessType="DistanceTravelled" DistanceTravelledBodyID="Trunk"/>
<BODY ID="Trunk" Mass="30" MOI="1 2 3 0 0 0" Position="0 0.01 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="LeftThigh" Mass="5" MOI="0.1 0.12 0.06 0.01 0.02 0.005" Position="0 0.15 0.6" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="LeftHip" Type="Hinge" Body1ID="Trunk" Body2ID="LeftThigh" HingeAnchor="Trunk 0 0.14 -0.2" HingeAxis="Trunk 0 1 0" StartAngleReference="0" ParamLoStop="-1" ParamHiStop="0.5"/>
<GEOM ID="LeftKnee" Type="Sphere" BodyID="LeftThigh" Position="LeftThigh 0 0 -0.2" Quaternion="LeftThigh 1 0 0 0" Radius="0.03"/>
<MUSCLE ID="LeftQuad" Type="MinettiAlexander" ForcePerUnitArea="300000" VMaxFactor="8.4" PCA="0.001" FibreLength="0.1" ActivationK="0.17" Strap="TwoPoint" OriginBodyID="Trunk" Origin="Trunk 0.1 0.12 -0.1" InsertionBodyID="LeftThigh" Insertion="LeftThigh 0.04 0.01 -0.2"/>
<DRIVER ID="LeftQuadDriver" Type="Cyclic" Target="LeftQuad" DurationValuePairs="0.5 1 0.5 0.1"/>
</GAITSYMODE>
)";

// The discard question of the previous test's unsaved edits, answered.
void discardUnsaved(MainWindow &w)
{
    if (w.document()->isModified())
        answerQuestion(QMessageBox::Discard);
}

// Answers the next Mirror dialog as a user does: the fields typed or picked, then Mirror (or
// Cancel). `seen` gets the fields as the dialog showed them: left, right, axis, and whether it
// said IOCONTROL will be written.
struct MirrorAnswer {
    QString left, right, axis; // empty: as they are
    bool drivers = false;
    bool cancel = false;
};
std::shared_ptr<bool> answerMirror(const MirrorAnswer &answer, QStringList *seen = nullptr)
{
    return whenModalNamed("MirrorDialog", [answer, seen](QWidget *modal) {
        auto *left = modal->findChild<QLineEdit *>("Left");
        auto *right = modal->findChild<QLineEdit *>("Right");
        auto *axis = modal->findChild<QComboBox *>("Axis");
        if (seen && left && right && axis)
            *seen = {left->text(), right->text(), axis->currentText(),
                     modal->findChild<QLabel *>("WrittenNote") ? "written" : "not written"};
        auto type = [](QLineEdit *field, const QString &text) {
            if (!field || text.isEmpty())
                return;
            field->setFocus();
            field->selectAll();
            QTest::keyClicks(field, text);
        };
        type(left, answer.left);
        type(right, answer.right);
        if (axis && !answer.axis.isEmpty())
            axis->setCurrentText(answer.axis);
        if (answer.drivers)
            if (auto *box = modal->findChild<QCheckBox *>("MirrorDrivers")) {
                box->setFocus();
                QTest::keyClick(box, Qt::Key_Space);
            }
        auto *buttons = modal->findChild<QDialogButtonBox *>();
        if (!answer.cancel && buttons)
            QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
        if (modal->isVisible())
            static_cast<QDialog *>(modal)->reject();
    });
}

// A click on the element in the Elements tree, once the tree has read the text.
bool clickInTree(MainWindow &w, const QString &kind, const QString &id)
{
    ElementTree *elements = w.elementTree();
    elements->refresh();
    QTreeWidget *tree = elements->tree();
    for (QTreeWidgetItemIterator it(tree); *it; ++it) {
        QTreeWidgetItem *item = *it;
        if (item->childCount() > 0 || item->text(0) != id)
            continue;
        for (QTreeWidgetItem *p = item->parent(); p; p = p->parent())
            p->setExpanded(true);
        tree->scrollToItem(item);
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {},
                          tree->visualItemRect(item).center());
        const auto selected = elements->selectedElement();
        if (selected && selected->kind == kind && selected->id == id)
            return true;
    }
    return false;
}

// Triggers a Mirror action and waits for the Apply that follows an edit (none when `edits` is
// false: cancelled or refused).
bool mirrorThrough(MainWindow &w, const QString &action, bool edits = true)
{
    if (!QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000))
        return false;
    const int loads = loadsEnded(w);
    if (!trigger(w, action))
        return false;
    if (!edits)
        return true;
    return QTest::qWaitFor([&] { return loadsEnded(w) > loads && w.loadsPending() == 0; }, 30000);
}

} // namespace

class TestMirror : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;
    QString m_model;

    bool openOneSided()
    {
        discardUnsaved(*m_window);
        return writeFile(m_model, kOneSided) && openAndWait(*m_window, m_model);
    }

private slots:
    void initTestCase()
    {
        m_model = m_dir.filePath("one-sided.xml");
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

    // A model that does not name its sides: the dialog offers Left, Right and y and says they
    // will be written; every Left element but the driver is mirrored, IOCONTROL gets the
    // strings, and it is all one step that Undo takes back whole.
    void everyLeftElementIsOneUndoStep()
    {
        MainWindow &w = *m_window;
        QVERIFY(openOneSided());
        const QString before = w.editor()->toPlainText();
        QStringList seen;
        auto answered = answerMirror({}, &seen);
        QVERIFY(mirrorThrough(w, "Mirror Every Left Element…"));
        QVERIFY(*answered);
        QCOMPARE(seen, QStringList({"Left", "Right", "y", "written"}));
        const QString after = w.editor()->toPlainText();
        QCOMPARE(attributeOf(w, "IOCONTROL", "", "SanityCheckLeft"), QString("Left"));
        QCOMPARE(attributeOf(w, "IOCONTROL", "", "SanityCheckRight"), QString("Right"));
        QCOMPARE(attributeOf(w, "IOCONTROL", "", "SanityCheckAxis"), QString("y"));
        QCOMPARE(attributeOf(w, "BODY", "RightThigh", "Position"), QString("0 -0.15 0.6"));
        QCOMPARE(attributeOf(w, "JOINT", "RightHip", "ParamLoStop"), QString("-0.5"));
        QCOMPARE(attributeOf(w, "JOINT", "RightHip", "HingeAxis"), QString("Trunk 0 -1 0"));
        QCOMPARE(attributeOf(w, "GEOM", "RightKnee", "BodyID"), QString("RightThigh"));
        // On the trunk, 0.01 m off the plane: through world coordinates, to roundoff.
        const QStringList origin = attributeOf(w, "MUSCLE", "RightQuad", "Origin").split(' ');
        QCOMPARE(origin.size(), 4);
        QCOMPARE(origin[0], QString("Trunk"));
        QCOMPARE(origin[1].toDouble(), 0.1);
        QVERIFY(std::abs(origin[2].toDouble() + 0.14) < 1e-15);
        QCOMPARE(origin[3].toDouble(), -0.1);
        QVERIFY(!after.contains("RightQuadDriver")); // drivers only when asked
        QVERIFY(w.modelInfo().bodies.contains("RightThigh"));
        // The mirrored model is symmetric as the sanity check sees it.
        const ModelDescription parsed =
            parseModelText(after.toStdString(), m_model.toStdString(), {});
        QVERIFY(!parsed.diagnostics.hasErrors());
        QVERIFY2(parsed.diagnostics.formatAll().find("left/right mismatch") == std::string::npos,
                 parsed.diagnostics.formatAll().c_str());

        QVERIFY(findAction(w, "Undo Mirror 4 Elements"));
        QVERIFY(trigger(w, "Undo Mirror 4 Elements"));
        QCOMPARE(w.editor()->toPlainText(), before);
        QVERIFY(!w.editor()->document()->isUndoAvailable());
        QVERIFY(trigger(w, "Redo Mirror 4 Elements"));
        QCOMPARE(w.editor()->toPlainText(), after);
    }

    // With the mirrors there, mirroring the selected element asks before it replaces its
    // counterpart: No changes nothing, Yes replaces it, as one step of its own.
    void replacingAsksFirst()
    {
        MainWindow &w = *m_window;
        if (!w.editor()->toPlainText().contains("RightThigh")) {
            QVERIFY(openOneSided());
            answerMirror({});
            QVERIFY(mirrorThrough(w, "Mirror Every Left Element…"));
        }
        // The left thigh made heavier by hand; its mirror is now out of date.
        QString text = w.editor()->toPlainText();
        const QString mass = "<BODY ID=\"LeftThigh\" Mass=\"5\"";
        QVERIFY(text.contains(mass));
        QTextCursor cursor(w.editor()->document());
        cursor.setPosition(int(text.indexOf(mass)) + int(mass.size()) - 2);
        cursor.setPosition(int(text.indexOf(mass)) + int(mass.size()) - 1, QTextCursor::KeepAnchor);
        cursor.insertText("6");
        QCOMPARE(attributeOf(w, "BODY", "LeftThigh", "Mass"), QString("6"));
        text = w.editor()->toPlainText();
        QVERIFY(clickInTree(w, "BODY", "LeftThigh"));

        QString question;
        answerMirror({});
        auto asked = answerQuestion(QMessageBox::No, &question);
        QVERIFY(mirrorThrough(w, "Mirror Selected Elements…", false));
        QVERIFY(QTest::qWaitFor([&] { return *asked; }, 5000));
        QVERIFY2(question.contains("BODY RightThigh already exists") &&
                     question.contains("Replace them with the mirrors?"),
                 qPrintable(question));
        QCOMPARE(w.editor()->toPlainText(), text);
        QCOMPARE(attributeOf(w, "BODY", "RightThigh", "Mass"), QString("5"));

        QVERIFY(clickInTree(w, "BODY", "LeftThigh"));
        answerMirror({});
        asked = answerQuestion(QMessageBox::Yes);
        QVERIFY(mirrorThrough(w, "Mirror Selected Elements…"));
        QVERIFY(*asked);
        QCOMPARE(attributeOf(w, "BODY", "RightThigh", "Mass"), QString("6"));
        QVERIFY(findAction(w, "Undo Mirror BODY LeftThigh"));
        QVERIFY(trigger(w, "Undo Mirror BODY LeftThigh"));
        QCOMPARE(w.editor()->toPlainText(), text);
    }

    // Ctrl + click selects several elements in the tree; they are mirrored together, as one
    // step, and the commands on one element then act on none of them.
    void severalSelectedElementsAreMirroredTogether()
    {
        MainWindow &w = *m_window;
        QVERIFY(openOneSided());
        const QString before = w.editor()->toPlainText();
        QVERIFY(clickInTree(w, "BODY", "LeftThigh"));
        QTreeWidget *tree = w.elementTree()->tree();
        QTreeWidgetItem *geom = nullptr;
        for (QTreeWidgetItemIterator it(tree); *it; ++it)
            if ((*it)->childCount() == 0 && (*it)->text(0) == "LeftKnee")
                geom = *it;
        QVERIFY(geom);
        tree->scrollToItem(geom);
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::ControlModifier,
                          tree->visualItemRect(geom).center());
        QCOMPARE(int(w.elementTree()->selectedElements().size()), 2);
        QVERIFY(!w.elementTree()->selectedElement());
        // Edit Element… with two selected says so and opens nothing.
        QVERIFY(trigger(w, "Edit Element…"));
        QCOMPARE(w.editor()->toPlainText(), before);

        QStringList seen;
        answerMirror({}, &seen);
        QVERIFY(mirrorThrough(w, "Mirror Selected Elements…"));
        QCOMPARE(attributeOf(w, "BODY", "RightThigh", "Position"), QString("0 -0.15 0.6"));
        QCOMPARE(attributeOf(w, "GEOM", "RightKnee", "BodyID"), QString("RightThigh"));
        QCOMPARE(attributeOf(w, "JOINT", "RightHip", "ID"), QString());
        QVERIFY(findAction(w, "Undo Mirror 2 Elements"));
        QVERIFY(trigger(w, "Undo Mirror 2 Elements"));
        QCOMPARE(w.editor()->toPlainText(), before);
    }

    // A model that names its sides: the dialog shows its strings and axis, writes nothing into
    // IOCONTROL, and drivers go with their muscles when asked for, half a cycle later.
    void theModelsStringsAreUsedAndDriversFollowWhenAsked()
    {
        MainWindow &w = *m_window;
        QString text = kOneSided;
        text.replace("<IOCONTROL OldStyleInputs=\"false\"/>",
                     "<IOCONTROL OldStyleInputs=\"false\" SanityCheckLeft=\"Left\" "
                     "SanityCheckRight=\"Dex\" SanityCheckAxis=\"Y\"/>");
        discardUnsaved(w);
        QVERIFY(writeFile(m_model, text.toUtf8()) && openAndWait(w, m_model));
        const QString ioControl = w.editor()->toPlainText().section("<GLOBAL", 0, 0);
        QStringList seen;
        answerMirror({"", "", "", true}, &seen);
        QVERIFY(mirrorThrough(w, "Mirror Every Left Element…"));
        QCOMPARE(seen, QStringList({"Left", "Dex", "y", "not written"}));
        QCOMPARE(w.editor()->toPlainText().section("<GLOBAL", 0, 0), ioControl);
        QCOMPARE(attributeOf(w, "BODY", "DexThigh", "Position"), QString("0 -0.15 0.6"));
        QCOMPARE(attributeOf(w, "DRIVER", "DexQuadDriver", "Target"), QString("DexQuad"));
        QCOMPARE(attributeOf(w, "DRIVER", "DexQuadDriver", "PhaseDelay"), QString("0.5"));
        QVERIFY(findAction(w, "Undo Mirror 5 Elements"));
    }

    // Cancel changes nothing; an element without a side is refused with the reason.
    void cancelAndRefusalChangeNothing()
    {
        MainWindow &w = *m_window;
        QVERIFY(openOneSided());
        const QString before = w.editor()->toPlainText();
        auto answered = answerMirror({"", "", "", false, true});
        QVERIFY(mirrorThrough(w, "Mirror Every Left Element…", false));
        QVERIFY(*answered);
        QCOMPARE(w.editor()->toPlainText(), before);

        QVERIFY(clickInTree(w, "BODY", "Trunk"));
        QString told;
        answerMirror({});
        auto asked = answerQuestion(QMessageBox::Ok, &told);
        QVERIFY(mirrorThrough(w, "Mirror Selected Elements…", false));
        QVERIFY(QTest::qWaitFor([&] { return *asked; }, 5000));
        QVERIFY2(told.contains("Nothing was mirrored") && told.contains("neither \"Left\" nor "
                                                                        "\"Right\""),
                 qPrintable(told));
        QCOMPARE(w.editor()->toPlainText(), before);
        QVERIFY(!w.editor()->document()->isUndoAvailable());
    }
};

int runMirrorTests(int argc, char **argv)
{
    TestMirror test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_mirror.moc"
