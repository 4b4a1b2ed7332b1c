// SPDX-License-Identifier: GPL-3.0-or-later
// Building and changing a model through the window's element commands and dialogs, driven as a
// user drives them: the menus by their visible text, the dialogs' fields by keys and clicks.
#include "GuiTestSupport.h"
#include "SchemaExamples.h"
#include "MainWindow.h"
#include "editing/ElementDialog.h"
#include "editing/ElementTree.h"
#include "editing/ModelEditing.h"

#include "config/AttributeSchema.h"
#include "config/ModelDescription.h"
#include "config/Plausibility.h"
#include "config/XmlReader.h"
#include "sim/Simulation.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QChartView>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTextCursor>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>

#include <set>

using namespace gaitsym;
using namespace gaitsym::gui;
using namespace gaitsym::gui::test;

namespace {

const QString kHandWritten = GAITSYM_TESTS_DIR "/gui/data/two-body-hinge.xml";
const QString kChimpanzee = GAITSYM_SHARED_DIR "/models/chimpanzee";

using Values = QList<QPair<QString, QString>>;

// Sets a dialog field as a user does: a text field's text is selected and typed over; a list's
// item is picked by typing its start. Returns what went wrong, or nothing.
QString setField(QWidget *dialog, const QString &attribute, const QString &value)
{
    auto *widget = dialog->findChild<QWidget *>(attribute);
    if (!widget)
        return "no field " + attribute;
    if (auto *line = qobject_cast<QLineEdit *>(widget)) {
        QTest::mouseClick(line, Qt::LeftButton);
        QTest::keyClick(line, Qt::Key_A, Qt::ControlModifier);
        if (value.isEmpty())
            QTest::keyClick(line, Qt::Key_Delete);
        else
            QTest::keyClicks(line, value);
        return line->text() == value ? QString() : attribute + " reads " + line->text();
    }
    if (auto *box = qobject_cast<QComboBox *>(widget)) {
        // A click opens the list, a click on the item picks it.
        auto now = [box] {
            return box->currentData().isValid() ? box->currentData().toString()
                                                : box->currentText();
        };
        if (now() == value)
            return {};
        int index = box->findData(value);
        if (index < 0)
            index = box->findText(value);
        if (index < 0)
            return attribute + " has no item " + value;
        QTest::mouseClick(box, Qt::LeftButton);
        QAbstractItemView *view = box->view();
        if (!QTest::qWaitFor([view] { return view->isVisible(); }, 5000))
            return attribute + "'s list did not open";
        // In the open list: to the top, down to the item, Return.
        QTest::keyClick(view, Qt::Key_Home);
        for (int i = 0; i < index; ++i)
            QTest::keyClick(view, Qt::Key_Down);
        QTest::keyClick(view, Qt::Key_Return);
        if (!QTest::qWaitFor([view] { return !view->isVisible(); }, 5000))
            return attribute + "'s list did not close";
        return now() == value ? QString() : attribute + " shows " + box->currentText();
    }
    if (auto *spin = qobject_cast<QSpinBox *>(widget)) {
        spin->setFocus();
        QTest::keyClick(spin, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(spin, value);
        QTest::keyClick(spin, Qt::Key_Tab);
        return QString::number(spin->value()) == value ? QString() : attribute + " is not " + value;
    }
    return attribute + " is not a field a test can type into";
}

QPushButton *okButton(QWidget *dialog)
{
    auto *box = dialog->findChild<QDialogButtonBox *>();
    return box ? box->button(QDialogButtonBox::Ok) : nullptr;
}

// Answers the next element dialog: the fields set in order, then OK. Problems go to `errors`.
std::shared_ptr<bool> fillAndAccept(const Values &values, QStringList *errors)
{
    return whenModal([values, errors](QWidget *modal) {
        for (const auto &[attribute, value] : values) {
            const QString problem = setField(modal, attribute, value);
            if (!problem.isEmpty())
                *errors << problem;
        }
        if (QPushButton *ok = okButton(modal))
            QTest::mouseClick(ok, Qt::LeftButton);
        if (modal->isVisible()) {
            if (auto *dialog = qobject_cast<ElementDialog *>(modal))
                *errors << "refused: " + dialog->problems().join("; ");
            static_cast<QDialog *>(modal)->reject();
        }
    });
}

// A Model menu command on a new element, answered with these values; waits for the Apply.
// Returns what went wrong, or nothing.
QString createThroughDialog(MainWindow &w, const QString &kind, const Values &values)
{
    QStringList errors;
    auto answered = fillAndAccept(values, &errors);
    const int loads = loadsEnded(w);
    if (!trigger(w, "New " + kind + "…"))
        return "no New " + kind + "… action";
    if (!QTest::qWaitFor([&] { return *answered; }, 20000))
        return "no dialog";
    if (!errors.isEmpty())
        return kind + ": " + errors.join("; ");
    if (!QTest::qWaitFor([&] { return loadsEnded(w) > loads && w.loadsPending() == 0; }, 30000))
        return "not applied";
    return {};
}

// Selects an element with a click on it in the Elements tree (its groups opened first, as a
// user would), once the tree has caught up with the text.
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
        if (item->childCount() > 0 || item->text(0) != (id.isEmpty() ? kind : id) ||
            !top->text(0).startsWith(kind + " ("))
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

double scoreOf(const QString &path)
{
    const ModelDescription model = parseModelFile(path.toStdString(), ParseOptions());
    if (model.diagnostics.hasErrors())
        return -1;
    Simulation sim(model, SimulationOptions());
    while (!sim.shouldQuit()) {
        sim.step();
        if (sim.testForCatastrophe())
            break;
    }
    return sim.fitness();
}

int warningsOf(const QString &path)
{
    const ModelDescription model = parseModelFile(path.toStdString(), ParseOptions());
    DiagnosticList checks;
    checkPlausibility(model, PlausibilityLimits(), PlausibilityInputs(), checks);
    return model.diagnostics.warningCount() + model.diagnostics.errorCount() +
           checks.warningCount() + checks.errorCount();
}

} // namespace

// createThroughDialog, failing the test with what went wrong (a macro, for the braces in the
// values).
#define CREATE(...)                                                                                \
    do {                                                                                           \
        const QString problem = createThroughDialog(__VA_ARGS__);                                  \
        QVERIFY2(problem.isEmpty(), qPrintable(problem));                                          \
    } while (false)

class TestModelBuilding : public QObject {
    Q_OBJECT

private slots:
    // The issue's first test: File ▸ New, then two bodies, a hinge with stops, a contact
    // geom, a muscle and its driver, all through the dialogs; run, save; the saved file loads
    // without warnings and scores what the hand-written file scores, bit for bit.
    void modelBuiltThroughDialogsRunsLikeTheHandWrittenOne()
    {
        QTemporaryDir dir;
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitForLoad(
            w, [&] { return trigger(w, "New"); }, false));
        QVERIFY(w.editor()->toPlainText().contains("<GLOBAL"));
        // The status window says what the new model lacks.
        QVERIFY(w.statusList()->count() > 0);

        CREATE(w, "BODY",
               {{"ID", "Thigh"},
                {"Mass", "2"},
                {"MOI", "0.02 0.02 0.005 0 0 0"},
                {"Position", "0 0 0.8"},
                {"Quaternion", "1 0 0 0"},
                {"LinearVelocity", "0.5 0 0"},
                {"AngularVelocity", "0 0 0"}});
        // The first body is the distance body and the one followed.
        const QString afterFirst = w.editor()->toPlainText();
        QVERIFY(afterFirst.contains("DistanceTravelledBodyID=\"Thigh\""));
        QVERIFY(afterFirst.contains("TrackBodyID=\"Thigh\""));
        CREATE(w, "BODY",
               {{"ID", "Shank"},
                {"Mass", "1"},
                {"MOI", "0.01 0.01 0.002 0 0 0"},
                {"Position", "0 0 0.35"},
                {"Quaternion", "1 0 0 0"},
                {"LinearVelocity", "0.5 0 0"},
                {"AngularVelocity", "0 0 0"}});
        CREATE(w, "JOINT",
               {{"Type", "Hinge"},
                {"ID", "Knee"},
                {"Body1ID", "Thigh"},
                {"Body2ID", "Shank"},
                {"HingeAnchor", "0 0 0.575"},
                {"HingeAxis", "0 1 0"},
                {"ParamLoStop", "-2"},
                {"ParamHiStop", "0.2"}});
        CREATE(w, "GEOM",
               {{"Type", "Sphere"},
                {"ID", "Foot"},
                {"BodyID", "Shank"},
                {"Position", "0 0 0.15"},
                {"Quaternion", "1 0 0 0"},
                {"Radius", "0.05"},
                {"Mu", "1"},
                {"ContactSoftERP", "0.2"},
                {"ContactSoftCFM", "1e-8"}});
        CREATE(w, "MUSCLE",
               {{"Type", "MinettiAlexander"},
                {"Strap", "TwoPoint"},
                {"ID", "Extensor"},
                {"OriginBodyID", "Thigh"},
                {"Origin", "0.05 0 0.7"},
                {"InsertionBodyID", "Shank"},
                {"Insertion", "0.05 0 0.45"},
                {"PCA", "0.001"},
                {"FibreLength", "0.1"},
                {"ForcePerUnitArea", "300000"},
                {"VMaxFactor", "8.4"},
                {"ActivationK", "0.17"}});
        CREATE(w, "DRIVER",
               {{"Type", "Cyclic"},
                {"ID", "ExtensorDriver"},
                {"TargetID", "Extensor"},
                {"DurationValuePairs", "0.1 1 0.1 0"}});
        QVERIFY2(w.lastStatus().time == 0 && w.modelInfo().bodies.size() == 2,
                 qPrintable(w.statusList()->item(0)->text()));

        // Run to the end.
        QVERIFY(trigger(w, "Run"));
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().ended; }, 60000));
        const double score = w.lastStatus().fitness;

        // Save asks where (the model is untitled).
        const QString saved = dir.filePath("built.xml");
        auto real = fileNamePrompts().saveFileName;
        fileNamePrompts().saveFileName = [saved](QWidget *, const QString &, const QString &,
                                                 const QString &) { return saved; };
        QVERIFY(trigger(w, "Save"));
        fileNamePrompts().saveFileName = real;
        QVERIFY(QFileInfo::exists(saved));
        QCOMPARE(warningsOf(saved), 0);
        QCOMPARE(warningsOf(kHandWritten), 0);
        const double handWritten = scoreOf(kHandWritten);
        QVERIFY(handWritten > 0.1);
        QCOMPARE(scoreOf(saved), handWritten); // the same file as the window ran
        QVERIFY2(score == handWritten, qPrintable(QString("%1 in the window, %2 hand-written")
                                                      .arg(score, 0, 'g', 17)
                                                      .arg(handWritten, 0, 'g', 17)));
    }

    // Editing one attribute of one chimpanzee element through its dialog changes that value
    // in the saved file and nothing else.
    void chimpanzeeEditChangesThatValueOnly()
    {
        QTemporaryDir dir;
        for (const QString &name : QDir(kChimpanzee).entryList(QDir::Files))
            QVERIFY(QFile::copy(kChimpanzee + "/" + name, dir.filePath(name)));
        const QString model = dir.filePath("model.xml");
        QFile::setPermissions(model, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        const QByteArray original = readFile(model);
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, model));
        QVERIFY(selectInTree(w, "JOINT", "LeftKneeJoint"));
        QStringList errors;
        auto answered = fillAndAccept({{"ParamHiStop", "0.25"}}, &errors);
        const int loads = loadsEnded(w);
        QVERIFY(trigger(w, "Edit Element…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join("\n")));
        QVERIFY(QTest::qWaitFor([&] { return loadsEnded(w) > loads; }, 30000));
        QVERIFY(trigger(w, "Save"));

        // The expected file: the original with that one value replaced.
        const QByteArray start = "ID=\"LeftKneeJoint\"";
        const qsizetype element = original.indexOf(start);
        QVERIFY(element > 0);
        const qsizetype elementStart = original.lastIndexOf('<', element);
        const qsizetype value = original.indexOf("ParamHiStop=\"", elementStart) + 13;
        QVERIFY(value > elementStart && value < original.indexOf('>', element));
        const qsizetype valueEnd = original.indexOf('"', value);
        QByteArray expected = original;
        expected.replace(value, valueEnd - value, "0.25");
        QVERIFY(expected != original);
        QCOMPARE(readFile(model), expected);
    }

    // A create, an edit, a rename and a delete with dependents, each one named step: undone,
    // the text is the original exactly; redone, the edited text.
    void undoAndRedoGiveBackEveryText()
    {
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kHandWritten, "undo.xml");
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, model));
        const QString original = w.editor()->toPlainText();
        auto hasAction = [&](const QString &text) { return findAction(w, text) != nullptr; };

        CREATE(w, "MARKER",
               {{"ID", "AnkleMarker"}, {"BodyID", "Shank"}, {"Position", "Shank 0 0 -0.2"}});
        QVERIFY(hasAction("Undo Create MARKER AnkleMarker"));

        QStringList errors;
        auto answered = fillAndAccept({{"TimeLimit", "1"}}, &errors);
        QVERIFY(trigger(w, "New GLOBAL…")); // the model's one GLOBAL, edited
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join("; ")));
        QVERIFY(hasAction("Undo Edit GLOBAL"));

        QVERIFY(selectInTree(w, "BODY", "Shank"));
        answered = whenModal([](QWidget *modal) {
            auto *line = modal->findChild<QLineEdit *>();
            QTest::keyClick(line, Qt::Key_A, Qt::ControlModifier);
            QTest::keyClicks(line, "Tibia");
            QTest::mouseClick(okButton(modal), Qt::LeftButton);
        });
        QVERIFY(trigger(w, "Rename Element…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        QVERIFY(hasAction("Undo Rename BODY Shank to Tibia"));
        const QString renamed = w.editor()->toPlainText();
        QVERIFY(!renamed.contains("Shank"));
        QCOMPARE(renamed.count("Tibia"), original.count("Shank") + 2); // the marker's two

        QVERIFY(selectInTree(w, "BODY", "Tibia"));
        QString question;
        auto asked = answerQuestion(QMessageBox::Yes, &question);
        QVERIFY(trigger(w, "Delete Element…"));
        QVERIFY(QTest::qWaitFor([&] { return *asked; }, 20000));
        // Everything on the shank goes with it.
        for (const char *dependent : {"JOINT Knee", "GEOM Foot", "MUSCLE Extensor",
                                      "DRIVER ExtensorDriver", "MARKER AnkleMarker"})
            QVERIFY2(question.contains(QLatin1String(dependent)), qPrintable(question));
        QVERIFY(hasAction("Undo Delete BODY Tibia"));
        const QString edited = w.editor()->toPlainText();
        QVERIFY(!edited.contains("Tibia") && !edited.contains("<JOINT") &&
                !edited.contains("<DRIVER"));
        QVERIFY(QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000));

        // Undone in turn, each named for its step.
        for (const char *step : {"Delete BODY Tibia", "Rename BODY Shank to Tibia", "Edit GLOBAL",
                                 "Create MARKER AnkleMarker"})
            QVERIFY2(trigger(w, "Undo " + QString(step)), step);
        QCOMPARE(w.editor()->toPlainText(), original);
        for (const char *step : {"Create MARKER AnkleMarker", "Edit GLOBAL",
                                 "Rename BODY Shank to Tibia", "Delete BODY Tibia"})
            QVERIFY2(trigger(w, "Redo " + QString(step)), step);
        QCOMPARE(w.editor()->toPlainText(), edited);
        QVERIFY(QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000));
    }

    // Deleting the body whose distance is the score asks which body takes its place.
    void deletingTheDistanceBodyAsksForAnother()
    {
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kHandWritten, "distance.xml");
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, model));
        QVERIFY(selectInTree(w, "BODY", "Thigh"));
        // The dependents listed, then: which body instead (Shank, the one left).
        auto chose = std::make_shared<bool>(false);
        auto asked = whenModal([chose](QWidget *modal) {
            whenModal([chose](QWidget *next) {
                *chose = true;
                QTest::mouseClick(okButton(next), Qt::LeftButton);
            });
            auto *box = qobject_cast<QMessageBox *>(modal);
            QTest::mouseClick(box->button(QMessageBox::Yes), Qt::LeftButton);
        });
        const int loads = loadsEnded(w);
        QVERIFY(trigger(w, "Delete Element…"));
        QVERIFY(*asked && *chose);
        QVERIFY(QTest::qWaitFor([&] { return loadsEnded(w) > loads; }, 30000));
        const QString text = w.editor()->toPlainText();
        QVERIFY(text.contains("DistanceTravelledBodyID=\"Shank\""));
        QVERIFY(text.contains("TrackBodyID=\"Shank\""));
        QVERIFY(!text.contains("Thigh"));
        QVERIFY2(w.modelInfo().bodies == QStringList{"Shank"},
                 qPrintable(w.statusList()->item(0)->text()));
    }

    // Duplicate copies the element under a new unique ID, as one named step.
    void duplicateGivesANewUniqueId()
    {
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kHandWritten, "duplicate.xml");
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, model));
        const QString before = w.editor()->toPlainText();
        QVERIFY(selectInTree(w, "GEOM", "Foot"));
        const int loads = loadsEnded(w);
        QVERIFY(trigger(w, "Duplicate Element"));
        QVERIFY(QTest::qWaitFor([&] { return loadsEnded(w) > loads; }, 30000));
        const QString after = w.editor()->toPlainText();
        QCOMPARE(after.count("<GEOM"), 2);
        QVERIFY(after.contains("ID=\"Foot_2\""));
        QVERIFY(findAction(w, "Undo Duplicate GEOM Foot"));
        // The copy differs from the original in its ID alone: the text grew by the element,
        // "_2", a line break and the indentation.
        QCOMPARE(after.size() - before.size(),
                 before.mid(before.indexOf("<GEOM"), before.indexOf("/>", before.indexOf("<GEOM")) +
                                                         2 - before.indexOf("<GEOM"))
                         .size() +
                     2 /* "_2" */ + 1 /* line break */ + 2 /* indentation */);
        QVERIFY(trigger(w, "Undo Duplicate GEOM Foot"));
        QCOMPARE(w.editor()->toPlainText(), before);
        QVERIFY(QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000));
    }

    // A driver's dialog plots its value over one cycle: 1 for 0.1 s, then 0 for 0.1 s.
    void driverDialogPlotsOneCycle()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, kHandWritten));
        QVERIFY(selectInTree(w, "DRIVER", "ExtensorDriver"));
        QList<QPointF> points;
        auto answered = whenModal([&](QWidget *modal) {
            if (auto *view = modal->findChild<QChartView *>("DriverPlot"))
                if (auto *series = qobject_cast<QLineSeries *>(view->chart()->series().value(0)))
                    points = series->points();
            static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(trigger(w, "Edit Element…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        QVERIFY(points.size() > 100);
        QCOMPARE(points.front().x(), 0.0);
        QVERIFY(qAbs(points.back().x() - 0.2) < 1e-12);
        for (const QPointF &p : points) {
            if (p.x() < 0.099)
                QCOMPARE(p.y(), 1.0);
            else if (p.x() > 0.101 && p.x() < 0.199)
                QCOMPARE(p.y(), 0.0);
        }
    }

    // "Use cursor" writes the 3D cursor's point in the world, or in the element's body's frame
    // at the model's start; an axis, the direction from the element's point to the cursor.
    void useCursorWritesThePointInTheChosenFrame()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, kHandWritten));
        // Thigh's centre is at (0, 0, 0.8), unturned, at the start.
        w.viewport()->placeCursor(Eigen::Vector3d(0.1, 0.02, 0.7), "Thigh");
        QStringList values;
        auto answered = whenModal([&](QWidget *modal) {
            auto *line = modal->findChild<QLineEdit *>("Position");
            for (int choice = 0; choice < 2; ++choice) {
                auto *button = modal->findChild<QToolButton *>("PositionUseCursor");
                // The button's menu: the first or the second entry.
                QTimer::singleShot(200, [choice] {
                    if (QWidget *menu = QApplication::activePopupWidget()) {
                        for (int i = 0; i <= choice; ++i)
                            QTest::keyClick(menu, Qt::Key_Down);
                        QTest::keyClick(menu, Qt::Key_Return);
                    }
                });
                QTest::mouseClick(button, Qt::LeftButton);
                QTest::qWait(400);
                values << line->text();
            }
            static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(trigger(w, "New MARKER…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        QCOMPARE(values.size(), 2);
        auto numbers = [](const QString &text) {
            QList<double> list;
            for (const QString &t : text.split(' ', Qt::SkipEmptyParts))
                list << t.toDouble();
            return list;
        };
        const QList<double> world = numbers(values[0]);
        QCOMPARE(world.size(), 3);
        QVERIFY(qAbs(world[0] - 0.1) < 1e-12 && qAbs(world[1] - 0.02) < 1e-12 &&
                qAbs(world[2] - 0.7) < 1e-12);
        QVERIFY2(values[1].startsWith("Thigh "), qPrintable(values[1]));
        const QList<double> local = numbers(values[1].mid(6));
        QCOMPARE(local.size(), 3);
        QVERIFY(qAbs(local[0] - 0.1) < 1e-12 && qAbs(local[1] - 0.02) < 1e-12 &&
                qAbs(local[2] + 0.1) < 1e-12);

        // A hinge's axis: from its anchor to the cursor.
        QString axis;
        answered = whenModal([&](QWidget *modal) {
            setField(modal, "HingeAnchor", "0 0 0.575");
            auto *button = modal->findChild<QToolButton *>("HingeAxisUseCursor");
            QTimer::singleShot(200, [] {
                if (QWidget *menu = QApplication::activePopupWidget()) {
                    QTest::keyClick(menu, Qt::Key_Down);
                    QTest::keyClick(menu, Qt::Key_Return);
                }
            });
            QTest::mouseClick(button, Qt::LeftButton);
            QTest::qWait(400);
            axis = modal->findChild<QLineEdit *>("HingeAxis")->text();
            static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(trigger(w, "New JOINT…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        const QList<double> d = numbers(axis);
        QCOMPARE(d.size(), 3);
        const Eigen::Vector3d expected = Eigen::Vector3d(0.1, 0.02, 0.125).normalized();
        QVERIFY2((Eigen::Vector3d(d[0], d[1], d[2]) - expected).norm() < 1e-11, qPrintable(axis));
    }

    // Under OldStyleInputs (the default before IOCONTROL says otherwise) GaitSym 2014 reads a
    // geom's Position as plain numbers, so the dialog does not write a body ID there.
    void oldStyleFilesGetPlainNumbers()
    {
        QTemporaryDir dir;
        QString text = QString::fromUtf8(readFile(kHandWritten));
        text.remove("<IOCONTROL OldStyleInputs=\"false\"/>");
        const QString model = dir.filePath("old.xml");
        QVERIFY(writeFile(model, text.toUtf8()));
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, model));
        QStringList problems;
        bool refused = false;
        auto answered = whenModal([&](QWidget *modal) {
            for (const auto &[field, value] :
                 Values{{"Radius", "0.05"}, {"Position", "Shank 0 0 -0.2"}})
                setField(modal, field, value);
            QTest::mouseClick(okButton(modal), Qt::LeftButton);
            refused = modal->isVisible();
            problems = qobject_cast<ElementDialog *>(modal)->problems();
            static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(trigger(w, "New GEOM…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        QVERIFY(refused);
        QVERIFY2(problems.join("\n").contains("reads plain numbers here, in the frame of BodyID"),
                 qPrintable(problems.join("\n")));
    }

    // While the text is not well-formed XML the commands are disabled and say why.
    void commandsWaitForWellFormedText()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, kHandWritten));
        QAction *edit = findAction(w, "Edit Element…");
        QVERIFY(edit && edit->isEnabled());
        QTextCursor cursor(w.editor()->document());
        cursor.movePosition(QTextCursor::End);
        w.editor()->setTextCursor(cursor);
        QTest::keyClicks(w.editor(), "<BODY");
        QVERIFY(QTest::qWaitFor([&] { return !edit->isEnabled(); }, 5000));
        QVERIFY2(edit->statusTip().contains("not well-formed XML (line"),
                 qPrintable(edit->statusTip()));
        QVERIFY(!findAction(w, "New BODY…")->isEnabled() ||
                !findAction(w, "New Element")->isEnabled());
        QVERIFY(trigger(w, "Undo"));
        QVERIFY(QTest::qWaitFor([&] { return edit->isEnabled(); }, 5000));
    }

    // The hinge's dialog as docs/gui.md shows it: every Hinge field, the parser's word; with
    // GAITSYM_DOCS_PICTURES set (tools/screenshot-dialog.sh), its picture is written there.
    void dialogPictureForTheDocs()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, kHandWritten));
        QVERIFY(selectInTree(w, "JOINT", "Knee"));
        QImage picture;
        QStringList missing, problems;
        auto answered = whenModal([&](QWidget *modal) {
            auto *dialog = qobject_cast<ElementDialog *>(modal);
            for (const char *field :
                 {"ID", "Type", "Body1ID", "Body2ID", "HingeAnchor", "HingeAxis",
                  "StartAngleReference", "ParamLoStop", "ParamHiStop"})
                if (!dialog->field(field))
                    missing << field;
            // An ID changes through Rename, which changes the references too.
            if (auto *id = qobject_cast<QLineEdit *>(dialog->field("ID")); !id || !id->isReadOnly())
                missing << "a read-only ID";
            // Its field's help is the tooltip.
            if (dialog->field("HingeAxis")->toolTip().isEmpty())
                missing << "HingeAxis's tooltip";
            QTest::qWait(400);
            problems = dialog->problems();
            picture = modal->grab().toImage();
            dialog->reject();
        });
        QVERIFY(trigger(w, "Edit Element…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        QVERIFY2(missing.isEmpty(), qPrintable(missing.join(", ")));
        QCOMPARE(problems, QStringList{"No problems"});
        QVERIFY(picture.width() >= 400 && picture.height() >= 400);
        const QString folder = qEnvironmentVariable("GAITSYM_DOCS_PICTURES");
        if (!folder.isEmpty())
            QVERIFY(picture.save(folder + "/element-dialog.png"));
    }

    // What GaitSym 2014 requires is always written (an empty hinge stop is refused), and an
    // error the element already had does not stop an edit of something else.
    void requiredIn2014IsWrittenAndOldErrorsDoNotBlock()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(waitForLoad(w, [&] { return trigger(w, "New"); }, false));
        // GLOBAL has no DistanceTravelledBodyID yet (there is no body): TimeLimit still edits.
        QStringList errors;
        auto answered = fillAndAccept({{"TimeLimit", "2"}}, &errors);
        QVERIFY(trigger(w, "New GLOBAL…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join("; ")));
        QVERIFY(w.editor()->toPlainText().contains("TimeLimit=\"2\""));

        CREATE(w, "BODY",
               {{"ID", "Thigh"}, {"Mass", "2"}, {"MOI", "0.02 0.02 0.005 0 0 0"},
                {"Position", "0 0 0.8"}, {"Quaternion", "1 0 0 0"}, {"LinearVelocity", "0 0 0"},
                {"AngularVelocity", "0 0 0"}});
        QStringList problems;
        bool refused = false;
        answered = whenModal([&](QWidget *modal) {
            for (const auto &[field, value] :
                 Values{{"Type", "Hinge"}, {"Body1ID", "World"}, {"Body2ID", "Thigh"},
                        {"HingeAnchor", "0 0 1"}, {"HingeAxis", "0 1 0"}, {"ParamHiStop", "1"}})
                setField(modal, field, value);
            QTest::qWait(300);
            QTest::mouseClick(okButton(modal), Qt::LeftButton);
            refused = modal->isVisible();
            problems = qobject_cast<ElementDialog *>(modal)->problems();
            static_cast<QDialog *>(modal)->reject();
        });
        QVERIFY(trigger(w, "New JOINT…"));
        QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
        QVERIFY(refused);
        QVERIFY2(problems.join("\n").contains("GaitSym 2014 requires ParamLoStop"),
                 qPrintable(problems.join("\n")));
    }

    // Every dialog refuses an invalid value, and says what the parser says of it.
    void everyDialogRefusesAnInvalidValueWithTheParsersMessage()
    {
        QTemporaryDir dir;
        const QString model = dir.filePath("refuse.xml");
        QVERIFY(writeFile(model, R"xml(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL IntegrationStepSize="1e-4" GravityVector="0 0 -9.81" ERP="0.2" CFM="1e-10"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false"
 FitnessType="DistanceTravelled" DistanceTravelledBodyID="Thigh" TimeLimit="1" BMR="0"
 MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"/>
<ENVIRONMENT Plane="0 0 1 0"/>
)xml" + QByteArray(gaitsym::test::kSchemaExamplePrelude) + "</GAITSYMODE>\n"));
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, model));
        const QString before = w.editor()->toPlainText();
        int dialogs = 0;
        for (const ElementDescription &e : elementDescriptions()) {
            const std::vector<std::string> none = {""};
            // Every Type; a muscle's straps with its first Type.
            std::vector<std::pair<std::string, std::string>> kinds;
            for (const std::string &type : e.types.empty() ? none : e.types)
                kinds.push_back({type, e.straps.empty() ? "" : e.straps.front()});
            for (size_t i = 1; i < e.straps.size(); ++i)
                kinds.push_back({e.types.front(), e.straps[i]});
            for (const auto &kind : kinds) {
                // Named copies, for the dialog's answer to capture.
                const std::string type = kind.first, strap = kind.second;
                // The value to spoil: the first number the element must have.
                const AttributeDescription *spoilt = nullptr;
                for (const AttributeDescription *a : attributesFor(e, type, strap))
                    if (!spoilt && isAlwaysWritten(*a) && a->use == Use::Model &&
                        (a->kind == ValueKind::Number || a->kind == ValueKind::PositiveNumber ||
                         a->kind == ValueKind::Angle || a->kind == ValueKind::Vector3 ||
                         a->kind == ValueKind::NumberList || a->kind == ValueKind::Integer))
                        spoilt = a;
                if (!spoilt)
                    for (const AttributeDescription *a : attributesFor(e, type, strap))
                        if (!spoilt && a->use == Use::Model &&
                            (a->kind == ValueKind::Number || a->kind == ValueKind::Vector3 ||
                             a->kind == ValueKind::NumberList || a->kind == ValueKind::Point))
                            spoilt = a;
                // INTERFACE and a Fixed joint have only lists of elements, which hold no wrong
                // value.
                if (e.name == "INTERFACE" || (e.name == "JOINT" && type == "Fixed"))
                    continue;
                // STATE: written by model-state files, not made in a dialog.
                if (std::none_of(e.attributes.begin(), e.attributes.end(),
                                 [](const AttributeDescription &a) { return a.use == Use::Model; }))
                    continue;
                // IOCONTROL reads its one number only with a sanity check.
                const QString bad = "x1";
                Values before;
                if (e.name == "IOCONTROL") {
                    spoilt = findAttribute(e, type, strap, "SanityCheckTolerance");
                    before = {{"SanityCheckLeft", "Left"},
                              {"SanityCheckRight", "Right"},
                              {"SanityCheckAxis", "y"}};
                }
                QVERIFY2(spoilt, qPrintable(QString::fromStdString(e.name + " " + type)));
                const QString name = QString::fromStdString(e.name + " " + type + " " + strap);
                QStringList shown, problems, failures;
                bool refused = false;
                auto answered = whenModal([&](QWidget *modal) {
                    auto *dialog = qobject_cast<ElementDialog *>(modal);
                    if (!dialog) {
                        failures << "not an element dialog";
                        modal->close();
                        return;
                    }
                    if (!type.empty()) {
                        const QString p = setField(modal, "Type", QString::fromStdString(type));
                        if (!p.isEmpty())
                            failures << p;
                    }
                    if (!strap.empty()) {
                        const QString p = setField(modal, "Strap", QString::fromStdString(strap));
                        if (!p.isEmpty())
                            failures << p;
                    }
                    // Every field the element needs, from the description's examples.
                    for (const AttributeDescription *a : attributesFor(e, type, strap)) {
                        const QString field = QString::fromStdString(attributeName(a->name));
                        auto *widget = dialog->field(field);
                        if (!widget || a->name == "Type" || a->name == "Strap")
                            continue;
                        const bool needed = isAlwaysWritten(*a) || field == "TargetID" ||
                                            field == "ViaPointBody0" || field == "CylinderAxis" ||
                                            (e.name == "DATATARGET" && type == "Scalar" &&
                                             (field == "TargetTimes" || field == "TargetValues"));
                        auto *line = qobject_cast<QLineEdit *>(widget);
                        if (!needed || (line && !line->text().isEmpty()))
                            continue;
                        if (auto *box = qobject_cast<QComboBox *>(widget);
                            box && !box->currentData().toString().isEmpty())
                            continue;
                        const QString p =
                            setField(modal, field, QString::fromStdString(a->example));
                        if (!p.isEmpty())
                            failures << p;
                    }
                    for (const auto &[field, value] : before)
                        if (const QString p = setField(modal, field, value); !p.isEmpty())
                            failures << p;
                    const QString p =
                        setField(modal, QString::fromStdString(attributeName(spoilt->name)), bad);
                    if (!p.isEmpty())
                        failures << p;
                    QTest::mouseClick(okButton(modal), Qt::LeftButton);
                    refused = modal->isVisible();
                    shown = dialog->problems();
                    // The parser's own word on the text OK would have made.
                    const QString candidate =
                        editedText(w.editor()->toPlainText(), dialog->edits());
                    const ModelDescription parsed = parseModelText(
                        candidate.toStdString(), model.toStdString(), ParseOptions());
                    for (const Diagnostic &d : parsed.diagnostics.items())
                        if (d.severity == Severity::Error &&
                            d.attribute == attributeName(spoilt->name))
                            problems << QString::fromStdString(d.message);
                    dialog->reject();
                });
                QVERIFY(trigger(w, QString::fromStdString("New " + e.name + "…")));
                QVERIFY(QTest::qWaitFor([&] { return *answered; }, 20000));
                QVERIFY2(failures.isEmpty(), qPrintable(name + ": " + failures.join("; ")));
                QVERIFY2(refused, qPrintable(name + " accepted " + bad));
                QVERIFY2(!problems.isEmpty(),
                         qPrintable(name + ": the parser finds no error in " +
                                    QString::fromStdString(spoilt->name) + "; the dialog shows " +
                                    shown.join(" | ")));
                QVERIFY2(shown.join("\n").contains(problems.front()),
                         qPrintable(name + " shows " + shown.join(" | ") + "; the parser says " +
                                    problems.front()));
                ++dialogs;
            }
        }
        QVERIFY(dialogs >= 30);
        QCOMPARE(w.editor()->toPlainText(), before);
    }
};

int runModelBuildingTests(int argc, char **argv)
{
    TestModelBuilding test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_modelbuilding.moc"
