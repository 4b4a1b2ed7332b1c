// SPDX-License-Identifier: GPL-3.0-or-later
// gaitsym-gui's window as a newcomer meets it, driven through its menus' actions, clicks and
// keys: every feature reachable, shortcuts that do not collide, no edit lost without a question,
// the editor never older than its file, framing where the meshes are, plots by simulated time,
// Follow kept across rebuilds, and the smaller things a user notices first.
#include "Bounds.h"
#include "GuiTestSupport.h"
#include "PlotDock.h"

#include <QChartView>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDirIterator>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QListView>
#include <QListWidget>
#include <QMimeData>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QValueAxis>

using namespace gaitsym;
using namespace gaitsym::gui;
using namespace gaitsym::gui::test;

namespace {

const QString kExample = GAITSYM_RESOURCE_DIR "/examples/walker/hopper.xml";
const QString kTyped = "<!-- typed by the user -->";

// Three free bodies without gravity: A at x = 0, B at x = 1 and one with a long ID at x = 2;
// INTERFACE TrackBodyID="A". Each BODY on a line of its own, so that a test can remove one.
const char *kThreeBodies = R"xml(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 0" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10"
        ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false"
        BMR="0" TimeLimit="0" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
        DistanceTravelledBodyID="RightDistalPhalanxOfTheHallux" FitnessType="DistanceTravelled"/>
<INTERFACE TrackBodyID="A"/>
<BODY ID="A" Mass="1" MOI="0.02 0.02 0.02 0 0 0" Position="0 0 0.5" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="B" Mass="1" MOI="0.02 0.02 0.02 0 0 0" Position="1 0 0.5" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="RightDistalPhalanxOfTheHallux" Mass="1" MOI="0.02 0.02 0.02 0 0 0" Position="2 0 0.5" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
</GAITSYMODE>
)xml";

// A tetrahedron mesh whose bounds are (1.9, 2.9, 0.9) to (2.1, 3.1, 1.1): far from the origin
// (New from Geometry lowers it onto the floor: (1.9, 2.9, 0) to (2.1, 3.1, 0.2)).
QString writeFarMesh(const QString &folder)
{
    const QString path = folder + "/far.obj";
    writeFile(path, "v 1.9 2.9 0.9\nv 2.1 2.9 0.9\nv 1.9 3.1 0.9\nv 1.9 2.9 1.1\n"
                    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    return path;
}

// Types at the end of the editor's text, as a user does.
void typeAtEnd(MainWindow &w, const QString &text)
{
    w.editor()->moveCursor(QTextCursor::End);
    QTest::keyClicks(w.editor(), text);
}

// Replaces the first `from` in the editor's text with `to`, as an edit (one undo step).
bool editInEditor(MainWindow &w, const QString &from, const QString &to)
{
    QTextCursor found = w.editor()->document()->find(from);
    if (found.isNull())
        return false;
    found.insertText(to);
    return true;
}

// Removes the editor's line that contains `text`.
bool removeLine(MainWindow &w, const QString &text)
{
    QTextCursor found = w.editor()->document()->find(text);
    if (found.isNull())
        return false;
    found.select(QTextCursor::BlockUnderCursor);
    found.removeSelectedText();
    return true;
}

// Picks an entry of a combo box from its popup with the mouse.
bool chooseInCombo(QComboBox *box, const QString &text)
{
    const int index = box->findText(text);
    if (index < 0)
        return false;
    box->showPopup();
    QAbstractItemView *view = box->view();
    if (!QTest::qWaitFor([&] { return view->isVisible(); }, 2000))
        return false;
    const QModelIndex item = view->model()->index(index, 0);
    view->scrollTo(item);
    QTest::qWait(50);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->visualRect(item).center());
    const bool chosen =
        QTest::qWaitFor([&] { return box->currentText() == text && !view->isVisible(); }, 2000);
    if (!chosen)
        qWarning("the combo box shows %s, its popup %s", qPrintable(box->currentText()),
                 view->isVisible() ? "open" : "closed");
    return chosen;
}

QPushButton *bannerButton(MainWindow &w, const QString &text)
{
    for (QPushButton *b : w.reloadBanner()->findChildren<QPushButton *>())
        if (b->text() == text)
            return b;
    return nullptr;
}

void dropFile(MainWindow &w, const QString &path)
{
    QMimeData data;
    data.setUrls({QUrl::fromLocalFile(path)});
    QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &data, Qt::LeftButton, {});
    QApplication::sendEvent(&w, &enter);
    QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &data, Qt::LeftButton, {});
    QApplication::sendEvent(&w, &drop);
}

} // namespace

class TestWindow : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    FileNamePrompts m_realPrompts;

    bool waitUntilEnded(MainWindow &w, int ms = 60000)
    {
        return QTest::qWaitFor([&] { return w.lastStatus().ended && !w.lastStatus().running; }, ms);
    }

private slots:
    void initTestCase()
    {
        m_realPrompts = fileNamePrompts();
        m_window = std::make_unique<MainWindow>();
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(openAndWait(*m_window, kExample));
    }

    void cleanup()
    {
        fileNamePrompts() = m_realPrompts;
        // Every test leaves the shared window with nothing unsaved.
        if (m_window && m_window->document()->isModified()) {
            auto answered = answerQuestion(QMessageBox::Discard);
            QVERIFY(openAndWait(*m_window, kExample));
        }
    }

    void cleanupTestCase() { m_window.reset(); }

    // Item 1: the features the code had but no menu reached.
    void everyFeatureIsInAMenu()
    {
        MainWindow &w = *m_window;
        for (const char *name : {"Real Time",
                                 "Time Limit…",
                                 "Output Selection…",
                                 "Save Default View",
                                 "Load Default View",
                                 "Save",
                                 "Save As…",
                                 "Find…",
                                 "Find Next",
                                 "Wrap Lines",
                                 "Apply",
                                 "Undo",
                                 "Redo",
                                 "Reload",
                                 "Restart",
                                 "Step Frame",
                                 "Frame the Model",
                                 "Keyboard Shortcuts",
                                 "About GaitSym",
                                 "Quit"})
            QVERIFY2(findAction(w, name), name);
        QVERIFY(findAction(w, "Real Time")->isCheckable());
    }

    // No two actions share a key; the platform's standard keys are where the platform puts
    // them; Help ▸ Keyboard Shortcuts lists every action that has one.
    void shortcutsAreUniqueAndListed()
    {
        MainWindow &w = *m_window;
        QHash<QString, QString> owner;
        QList<QAction *> withKeys;
        QSet<QAction *> seen;
        for (QAction *a : w.findChildren<QAction *>()) {
            if (seen.contains(a))
                continue;
            seen.insert(a);
            if (!a->shortcuts().isEmpty())
                withKeys.push_back(a);
            for (const QKeySequence &key : a->shortcuts()) {
                const QString k = key.toString();
                QVERIFY2(!owner.contains(k),
                         qPrintable(k + " is both " + owner.value(k) + " and " + a->text()));
                owner.insert(k, a->text());
            }
        }
        const std::pair<const char *, QKeySequence::StandardKey> standard[] = {
            {"New", QKeySequence::New},         {"Open…", QKeySequence::Open},
            {"Save", QKeySequence::Save},
            {"Save As…", QKeySequence::SaveAs}, {"Find…", QKeySequence::Find},
            {"Undo", QKeySequence::Undo},       {"Redo", QKeySequence::Redo},
            {"Quit", QKeySequence::Quit}};
        for (const auto &[name, key] : standard) {
            // Where the platform has no key for it, ours (Save As: Ctrl+Shift+S).
            const QList<QKeySequence> keys = QKeySequence::keyBindings(key);
            if (keys.isEmpty())
                QVERIFY2(!findAction(w, name)->shortcuts().isEmpty(), name);
            else
                QCOMPARE(findAction(w, name)->shortcuts(), keys);
        }
        // Ctrl+N is File ▸ New (an empty model); GaitSym 2014's Ctrl+F is Find.
        QCOMPARE(findAction(w, "New from Geometry…")->shortcut(), QKeySequence("Ctrl+Shift+N"));
        QCOMPARE(findAction(w, "Step Frame")->shortcut(), QKeySequence("Ctrl+Shift+T"));

        // docs/gui.md's table has a row naming each menu action with its key.
        const QStringList rows = QString::fromUtf8(readFile(GAITSYM_DOCS_DIR "/gui.md"))
                                     .split('\n')
                                     .filter(QRegularExpression("^\\|"));
        QVERIFY(!rows.isEmpty());
        for (QAction *a : withKeys) {
            const QString name = QString(a->text()).remove('&');
            if (!findAction(w, name))
                continue;
            const QString key = a->shortcut().toString(QKeySequence::PortableText);
            bool documented = false;
            for (const QString &row : rows)
                documented |= row.contains(name) && row.contains(key);
            QVERIFY2(documented, qPrintable(name + " " + key + " is not in docs/gui.md"));
        }

        QString listed;
        auto answered = answerQuestion(QMessageBox::Close, &listed);
        QVERIFY(trigger(w, "Keyboard Shortcuts"));
        QVERIFY(*answered);
        for (QAction *a : withKeys) {
            if (!findAction(w, QString(a->text()).remove('&')))
                continue; // not a menu's (a dock's own)
            QVERIFY2(listed.contains(QString(a->text()).remove('&')), qPrintable(a->text()));
            for (const QKeySequence &k : a->shortcuts())
                QVERIFY2(listed.contains(k.toString(QKeySequence::NativeText).toHtmlEscaped()),
                         qPrintable(a->text() + ": " + k.toString()));
        }
    }

    // Item 1: Real Time from the menu keeps simulated time with the clock (without it the
    // hopper runs its 3 s in about 1.5 s).
    void realTimeKeepsPaceWithTheClock()
    {
        MainWindow &w = *m_window;
        QVERIFY(triggerAndWaitForLoad(w, "Restart"));
        QAction *realTime = findAction(w, "Real Time");
        QVERIFY(realTime);
        realTime->trigger();
        QVERIFY(realTime->isChecked());
        QVERIFY(trigger(w, "Run"));
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().running && w.lastStatus().steps > 0; },
                                10000));
        QElapsedTimer clock;
        clock.start();
        const double start = w.lastStatus().time;
        QTest::qWait(1500);
        const double simulated = w.lastStatus().time - start, wall = clock.elapsed() / 1000.0;
        QVERIFY(trigger(w, "Pause"));
        QVERIFY(QTest::qWaitFor([&] { return !w.lastStatus().running; }, 10000));
        realTime->trigger();
        QVERIFY(!realTime->isChecked());
        QVERIFY2(std::abs(simulated - wall) < 0.25 * wall,
                 qPrintable(QString("%1 s simulated in %2 s").arg(simulated).arg(wall)));
    }

    // Item 1: Time Limit… from the menu ends the next run there.
    void timeLimitFromTheMenu()
    {
        MainWindow &w = *m_window;
        QVERIFY(setTimeLimit(w, 0.05));
        QVERIFY(triggerAndWaitForLoad(w, "Restart"));
        QCOMPARE(w.modelInfo().timeLimit, 0.05);
        QVERIFY(trigger(w, "Run"));
        QVERIFY(waitUntilEnded(w));
        QVERIFY2(std::abs(w.lastStatus().time - 0.05) <= 1e-4 + 1e-12,
                 qPrintable(QString::number(w.lastStatus().time)));
        QVERIFY(setTimeLimit(w, 0));
        QVERIFY(triggerAndWaitForLoad(w, "Restart"));
        QCOMPARE(w.modelInfo().timeLimit, 3.0);
    }

    // Item 1: Output Selection… from the menu writes the ticked elements' dump files.
    void outputSelectionFromTheMenu()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        auto choose = [&](const QStringList &ids) {
            return whenModal([ids, &dir](QWidget *modal) {
                auto *dialog = qobject_cast<QDialog *>(modal);
                auto *list = modal->findChild<QListWidget *>();
                auto *folder = modal->findChild<QLineEdit *>();
                if (!dialog || !list || !folder) {
                    modal->close();
                    return;
                }
                for (int i = 0; i < list->count(); ++i)
                    list->item(i)->setCheckState(
                        ids.contains(list->item(i)->text()) ? Qt::Checked : Qt::Unchecked);
                folder->setText(dir.path());
                auto *buttons = modal->findChild<QDialogButtonBox *>();
                QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
            });
        };
        auto answered = choose({"Pelvis", "LeftKneeExtensor"});
        QVERIFY(triggerAndWaitForLoad(w, "Output Selection…"));
        QVERIFY(*answered);
        QVERIFY(trigger(w, "Step Frame")); // 100 steps
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().steps == 100; }, 20000));
        answered = choose({});
        QVERIFY(triggerAndWaitForLoad(w, "Output Selection…")); // the files are complete
        for (const char *name :
             {"Pelvis.dump", "LeftKneeExtensor.dump", "LeftKneeExtensorStrap.dump"}) {
            const QList<QByteArray> lines = readFile(dir.filePath(name)).split('\n');
            QVERIFY2(lines.first().startsWith("Time"), name);
            QVERIFY2(lines.size() >= 100, name);
        }
    }

    // Item 1: Save Default View and Load Default View from the View menu.
    void defaultViewFromTheMenu()
    {
        MainWindow &w = *m_window;
        render::Camera &c = w.viewport()->camera();
        c.azimuthDegrees = 21;
        c.distance = 4.5;
        c.target = {0.5, 0.25, 0.75};
        QVERIFY(trigger(w, "Save Default View"));
        c.azimuthDegrees = 80;
        c.distance = 9;
        c.target = {0, 0, 0};
        QVERIFY(trigger(w, "Load Default View"));
        QCOMPARE(c.azimuthDegrees, 21.0);
        QCOMPARE(c.distance, 4.5);
        QVERIFY((c.target - Eigen::Vector3d(0.5, 0.25, 0.75)).norm() < 1e-12);
    }

    // Items 2–4: every path that replaces the editor's text asks first when it has unsaved
    // changes; Cancel keeps the text, Discard lets the path go on.
    void unsavedTextIsAskedAbout_data()
    {
        QTest::addColumn<QString>("path");
        for (const char *path : {"Reload", "banner Reload", "Open", "Open Recent",
                                 "New from Geometry", "drop", "diagnostic of another file"})
            QTest::newRow(path) << QString(path);
    }

    void unsavedTextIsAskedAbout()
    {
        QFETCH(QString, path);
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kExample, "model.xml");
        const QString other = copyOf(dir.path(), kExample, "other.xml");
        QVERIFY(writeFile(other, readFile(other) + "<!-- the other file -->\n"));
        QVERIFY(openAndWait(w, other)); // in Open Recent from now on
        QVERIFY(openAndWait(w, model));

        std::function<bool()> replace;
        QString replacement; // in the editor once the path has replaced the text
        if (path == "Reload" || path == "banner Reload") {
            QVERIFY(writeFile(model, readFile(model) + "<!-- changed elsewhere -->\n"));
            replacement = "<!-- changed elsewhere -->";
            if (path == "Reload") {
                replace = [&] { return trigger(w, "Reload"); };
            } else {
                QVERIFY(QTest::qWaitFor([&] { return w.reloadBanner()->isVisible(); }, 5000));
                replace = [&] {
                    QTest::mouseClick(bannerButton(w, "Reload"), Qt::LeftButton);
                    return true;
                };
            }
        } else if (path == "Open") {
            fileNamePrompts().openFileName = [&](QWidget *, const QString &, const QString &,
                                                 const QString &) { return other; };
            replace = [&] { return trigger(w, "Open…"); };
            replacement = "<!-- the other file -->";
        } else if (path == "Open Recent") {
            replace = [&] { return trigger(w, QFileInfo(other).absoluteFilePath()); };
            replacement = "<!-- the other file -->";
        } else if (path == "New from Geometry") {
            const QString mesh = writeFarMesh(dir.path());
            fileNamePrompts().openFileNames = [mesh](QWidget *, const QString &, const QString &,
                                                     const QString &) { return QStringList{mesh}; };
            replace = [&] { return trigger(w, "New from Geometry…"); };
            replacement = "New from Geometry";
        } else if (path == "drop") {
            replace = [&] {
                dropFile(w, other);
                return true;
            };
            replacement = "<!-- the other file -->";
        } else {
            const QString bad = dir.filePath("bad.xml");
            QVERIFY(writeFile(bad, "<?xml version=\"1.0\"?>\n<GAITSYMODE>\n<BODY ID=\"B\" "
                                   "Mass=\"x\"/>\n</GAITSYMODE>\n"));
            QVERIFY(openAndWait(w, bad, false));
            replace = [&] {
                for (int i = 0; i < w.statusList()->count(); ++i)
                    if (w.statusList()->item(i)->text().contains("bad.xml:3:")) {
                        const QRect r = w.statusList()->visualItemRect(w.statusList()->item(i));
                        QTest::mouseClick(w.statusList()->viewport(), Qt::LeftButton, {},
                                          r.center());
                        return true;
                    }
                return false;
            };
            replacement = "Mass=\"x\"";
        }

        typeAtEnd(w, kTyped);
        QVERIFY(w.document()->isModified());
        QString question;
        auto asked = answerQuestion(QMessageBox::Cancel, &question);
        QVERIFY(replace());
        QVERIFY2(QTest::qWaitFor([&] { return *asked; }, 5000), "no question was asked");
        QTest::qWait(300); // a load that should not have started would be done by now
        QVERIFY(question.contains("model.xml"));
        QVERIFY(w.editor()->toPlainText().contains(kTyped));
        QCOMPARE(w.document()->path(), QFileInfo(model).absoluteFilePath());

        asked = answerQuestion(QMessageBox::Discard);
        // New from Geometry's import dialog comes after the question.
        if (path == "New from Geometry")
            answerMeshImport();
        QVERIFY(replace());
        QVERIFY(QTest::qWaitFor([&] { return w.editor()->toPlainText().contains(replacement); },
                                20000));
        QVERIFY(*asked);
        QVERIFY(!w.editor()->toPlainText().contains(kTyped));
        // New from Geometry's bodies are an import into File ▸ New's model: an edit not saved.
        QCOMPARE(w.document()->isModified(), path == "New from Geometry");
        QVERIFY(!readFile(model).contains(kTyped.toUtf8()));
        QTest::qWait(200);
        if (w.document()->isModified())
            answerQuestion(QMessageBox::Discard);
        QVERIFY(openAndWait(w, kExample));
    }

    // The question's Save writes the text first, then the path goes on.
    void saveInTheQuestionWritesFirst()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kExample, "model.xml");
        QVERIFY(openAndWait(w, model));
        typeAtEnd(w, kTyped);
        auto asked = answerQuestion(QMessageBox::Save);
        QVERIFY(openAndWait(w, kExample));
        QVERIFY(*asked);
        QVERIFY(readFile(model).endsWith(kTyped.toUtf8()));
    }

    // Item 2: Reload shows the file as it is now, and Save after it keeps the newer text.
    void reloadShowsTheNewerFile()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kExample, "model.xml");
        QVERIFY(openAndWait(w, model));
        QVERIFY(writeFile(model, readFile(model) + "<!-- newer -->\n"));
        QVERIFY(triggerAndWaitForLoad(w, "Reload"));
        QCOMPARE(w.editor()->toPlainText(), QString::fromUtf8(readFile(model)));
        const QByteArray newer = readFile(model);
        QVERIFY(trigger(w, "Save"));
        QCOMPARE(readFile(model), newer);

        // The banner's Reload does the same.
        QVERIFY(writeFile(model, newer + "<!-- newer still -->\n"));
        QVERIFY(QTest::qWaitFor([&] { return w.reloadBanner()->isVisible(); }, 5000));
        const int loads = w.loadsCompleted();
        QTest::mouseClick(bannerButton(w, "Reload"), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.loadsCompleted() > loads; }, 20000));
        QCOMPARE(w.editor()->toPlainText(), QString::fromUtf8(readFile(model)));
        QVERIFY(!w.reloadBanner()->isVisible());
        QVERIFY(openAndWait(w, kExample));
    }

    // Save never writes the editor's text over a file that changed since it was read, unless
    // the user says so.
    void saveAsksBeforeOverwritingANewerFile()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kExample, "model.xml");
        QVERIFY(openAndWait(w, model));
        typeAtEnd(w, kTyped);
        QVERIFY(writeFile(model, readFile(model) + "<!-- newer -->\n"));
        const QByteArray newer = readFile(model);
        QString question;
        auto asked = answerQuestion(QMessageBox::Cancel, &question);
        QVERIFY(trigger(w, "Save"));
        QVERIFY(*asked);
        QVERIFY(question.contains("changed on disk"));
        QCOMPARE(readFile(model), newer);
        asked = answerQuestion(QMessageBox::Save);
        QVERIFY(trigger(w, "Save"));
        QVERIFY(*asked);
        QVERIFY(readFile(model).endsWith(kTyped.toUtf8()));
        QVERIFY(!w.document()->isModified());
        QVERIFY(openAndWait(w, kExample));
    }

    // Item 3: after a failed open, a click on one of its diagnostics shows that file, and Save
    // writes it there, not over the model that stays loaded.
    void diagnosticOfAnotherFileIsSavedToThatFile()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kExample, "model.xml");
        const QByteArray modelBytes = readFile(model);
        QVERIFY(openAndWait(w, model));
        const QString bad = dir.filePath("bad.xml");
        QVERIFY(writeFile(bad, "<?xml version=\"1.0\"?>\n<GAITSYMODE>\n<BODY ID=\"B\" "
                               "Mass=\"x\"/>\n</GAITSYMODE>\n"));
        QVERIFY(openAndWait(w, bad, false));
        QListWidgetItem *error = nullptr;
        for (int i = 0; i < w.statusList()->count(); ++i)
            if (w.statusList()->item(i)->text().contains("bad.xml:3:"))
                error = w.statusList()->item(i);
        QVERIFY(error);
        QTest::mouseClick(w.statusList()->viewport(), Qt::LeftButton, {},
                          w.statusList()->visualItemRect(error).center());
        QCOMPARE(w.document()->path(), QFileInfo(bad).absoluteFilePath());
        QVERIFY(w.windowTitle().contains("bad.xml"));
        QCOMPARE(w.editor()->textCursor().blockNumber(), 2);
        QVERIFY(editInEditor(w, "Mass=\"x\"", "Mass=\"2\""));
        QVERIFY(trigger(w, "Save"));
        QVERIFY(readFile(bad).contains("Mass=\"2\""));
        QCOMPARE(readFile(model), modelBytes);
        QVERIFY(openAndWait(w, kExample));
    }

    // Item 4: Quit asks; Cancel keeps the window and the text, Save writes it and quits.
    void quitAsksAboutUnsavedText()
    {
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kExample, "model.xml");
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndWait(w, model));
        typeAtEnd(w, kTyped);
        auto asked = answerQuestion(QMessageBox::Cancel);
        QVERIFY(trigger(w, "Quit"));
        QVERIFY(*asked);
        QVERIFY(w.isVisible());
        QVERIFY(w.editor()->toPlainText().contains(kTyped));
        asked = answerQuestion(QMessageBox::Save);
        QVERIFY(trigger(w, "Quit"));
        QVERIFY(*asked);
        QVERIFY(!w.isVisible());
        QVERIFY(readFile(model).endsWith(kTyped.toUtf8()));
    }

    // Item 4: the title names the file and marks unsaved changes.
    void titleShowsTheFileAndUnsavedChanges()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kExample, "titled.xml");
        QVERIFY(openAndWait(w, model));
        QVERIFY(w.windowTitle().contains("titled.xml[*]"));
        QVERIFY(!w.isWindowModified());
        typeAtEnd(w, " ");
        QVERIFY(w.isWindowModified());
        QVERIFY(trigger(w, "Save"));
        QVERIFY(!w.isWindowModified());
        QVERIFY(trigger(w, "Undo"));
        QVERIFY(w.isWindowModified());
        QVERIFY(trigger(w, "Save"));
        QVERIFY(openAndWait(w, kExample));
    }

    // Item 4: a model made by New from Geometry is saved where the user says (its first Save
    // asks, as Save As does), and Save writes there from then on.
    void saveAsPutsANewModelWhereTheUserSays()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString mesh = writeFarMesh(dir.path());
        fileNamePrompts().openFileNames = [mesh](QWidget *, const QString &, const QString &,
                                                 const QString &) { return QStringList{mesh}; };
        answerMeshImport();
        QVERIFY(triggerAndWaitForLoad(w, "New from Geometry…"));
        const QString temporary = w.document()->path();
        QVERIFY(temporary.endsWith("/far.xml"));
        const QString chosen = dir.filePath("mine.xml");
        fileNamePrompts().saveFileName = [chosen](QWidget *, const QString &, const QString &,
                                                  const QString &) { return chosen; };
        const QByteArray before = readFile(temporary);
        QVERIFY(w.document()->isTemporary());
        QVERIFY(trigger(w, "Save"));
        QCOMPARE(QString::fromUtf8(readFile(chosen)), w.editor()->toPlainText());
        QVERIFY(!w.document()->isTemporary());
        QCOMPARE(w.document()->path(), chosen);
        QVERIFY(w.windowTitle().contains("mine.xml"));
        QVERIFY(w.recentFiles().contains(chosen));
        fileNamePrompts().saveFileName = [](QWidget *, const QString &, const QString &,
                                            const QString &) { return QString(); };
        typeAtEnd(w, kTyped);
        QVERIFY(trigger(w, "Save"));
        QVERIFY(readFile(chosen).endsWith(kTyped.toUtf8()));
        QCOMPARE(readFile(temporary), before);
        // Save As… to yet another file.
        const QString another = dir.filePath("another.xml");
        fileNamePrompts().saveFileName = [another](QWidget *, const QString &, const QString &,
                                                   const QString &) { return another; };
        QVERIFY(trigger(w, "Save As…"));
        QCOMPARE(readFile(another), readFile(chosen));
        QCOMPARE(w.document()->path(), another);
        // Apply runs the saved file's text as the model of mine.xml.
        QVERIFY(triggerAndWaitForLoad(w, "Apply"));
        QCOMPARE(w.currentFile(), another);
        QVERIFY(openAndWait(w, kExample));
    }

    // Item 5: Frame the Model aims at the meshes, not at the bodies' origins.
    void frameTheModelAimsAtTheMeshes()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString mesh = writeFarMesh(dir.path());
        fileNamePrompts().openFileNames = [mesh](QWidget *, const QString &, const QString &,
                                                 const QString &) { return QStringList{mesh}; };
        answerMeshImport();
        QVERIFY(triggerAndWaitForLoad(w, "New from Geometry…"));
        QVERIFY(QTest::qWaitFor(
            [&] {
                const auto s = w.viewport()->currentScene();
                return s && s->bodies.size() == 1 && s->bodies[0].mesh;
            },
            10000));
        render::Camera &c = w.viewport()->camera();
        c.target = {0, 0, 0};
        c.distance = 20;
        QVERIFY(trigger(w, "Frame the Model"));
        // The centre of the mesh's box, lowered with it onto the floor (by 0.9 m).
        const Eigen::Vector3d centre(2, 3, 0.1);
        QVERIFY2(
            (c.target - centre).norm() < 1e-6,
            qPrintable(QString("%1 %2 %3").arg(c.target.x()).arg(c.target.y()).arg(c.target.z())));
        // The mesh's box, 0.2 m across, fills the viewport but for render::kFramingFill's
        // margin: every corner inside it, one on it (within a pixel).
        const int width = w.viewport()->width(), height = w.viewport()->height();
        const double mx = (1 - render::kFramingFill) / 2 * width,
                     my = (1 - render::kFramingFill) / 2 * height;
        double slack = 1e30;
        for (int i = 0; i < 8; ++i) {
            const Eigen::Vector3d corner =
                centre +
                Eigen::Vector3d(i & 1 ? 0.1 : -0.1, i & 2 ? 0.1 : -0.1, i & 4 ? 0.1 : -0.1);
            const Eigen::Vector2d p = c.project(corner, width, height);
            slack =
                std::min({slack, p.x() - mx, width - mx - p.x(), p.y() - my, height - my - p.y()});
        }
        QVERIFY2(slack > -1e-3 && slack < 1,
                 qPrintable(QString("the nearest corner is %1 px inside the margin").arg(slack)));
        answerQuestion(QMessageBox::Discard); // the imported body is not saved
        QVERIFY(openAndWait(w, kExample));
    }

    // Item 6: the plot has a point every millisecond of simulated time, whatever the machine:
    // 501 for a 0.5 s run; its labels are whole.
    void plotSamplesBySimulatedTime()
    {
        MainWindow &w = *m_window;
        PlotDock *plot = w.plotDock();
        QComboBox *box = plot->quantityBox();
        QVERIFY(chooseInCombo(box, "Pelvis Z (m)"));
        QVERIFY(setTimeLimit(w, 0.5));
        QVERIFY(triggerAndWaitForLoad(w, "Restart"));
        QVERIFY(trigger(w, "Run"));
        QVERIFY(waitUntilEnded(w));
        QTest::qWait(200);
        const QList<QPointF> points = plot->series()->points();
        const double timeMin = plot->timeAxis()->min(), timeMax = plot->timeAxis()->max();
        QList<QString> labels;
        for (QGraphicsItem *item : plot->chartView()->scene()->items())
            if (auto *text = dynamic_cast<QGraphicsTextItem *>(item))
                labels.push_back(text->toPlainText());
        QVERIFY(setTimeLimit(w, 0));
        QVERIFY(triggerAndWaitForLoad(w, "Restart"));
        QCOMPARE(plot->series()->count(), 1); // the state at t = 0
        QCOMPARE(points.size(), 501);
        QCOMPARE(points.first().x(), 0.0);
        for (qsizetype i = 1; i < points.size(); ++i)
            QVERIFY2(std::abs(points[i].x() - points[i - 1].x() - 1e-3) < 1e-9,
                     qPrintable(QString::number(points[i].x())));
        QVERIFY(std::abs(points.last().x() - 0.5) < 1e-9);
        QVERIFY(labels.contains("time (s)"));
        for (const QString &label : labels)
            QVERIFY2(!label.contains(QChar(0x2026)) && !label.contains("..."), qPrintable(label));
        QVERIFY(timeMax >= 0.5 - 1e-9 && timeMin <= 0);
    }

    // Item 6: at most 20,000 points, thinned evenly so that the whole run stays: the hopper's
    // 3 s sampled every step (interval 0) keeps every other step.
    void plotKeepsTheWholeRunWithinItsLimit()
    {
        MainWindow &w = *m_window;
        auto setInterval = [](double seconds) {
            return [seconds](QDialog *dialog) {
                if (auto *spin = dialog->findChild<QDoubleSpinBox *>("Plotsampleinterval(s)"))
                    spin->setValue(seconds);
            };
        };
        QVERIFY(changePreferences(w, setInterval(0)));
        QCOMPARE(w.preferences().plotInterval, 0.0);
        QVERIFY(chooseInCombo(w.plotDock()->quantityBox(), "Time (s)"));
        QVERIFY(triggerAndWaitForLoad(w, "Restart"));
        QVERIFY(trigger(w, "Run"));
        QVERIFY(waitUntilEnded(w));
        QTest::qWait(200);
        const QList<QPointF> points = w.plotDock()->series()->points();
        const long long steps = w.lastStatus().steps;
        QVERIFY2(steps + 1 > PlotDock::kMaxPoints, qPrintable(QString::number(steps)));
        QVERIFY(points.size() <= PlotDock::kMaxPoints);
        QCOMPARE(qsizetype(points.size()), qsizetype(steps / 2 + 1));
        QCOMPARE(points.first().x(), 0.0);
        for (qsizetype i = 1; i < points.size(); ++i)
            QVERIFY(std::abs(points[i].x() - points[i - 1].x() - 2e-4) < 1e-9);
        for (const QPointF &p : points)
            QCOMPARE(p.y(), p.x());
        QVERIFY(changePreferences(w, setInterval(0.001)));
        QVERIFY(triggerAndWaitForLoad(w, "Restart"));
    }

    // Item 7: Follow keeps the user's choice across Restart, Apply and Reload; it falls back to
    // TrackBodyID when the body is gone, and to none when that is gone too.
    void followKeepsTheUsersChoice()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = dir.filePath("three.xml");
        QVERIFY(writeFile(model, kThreeBodies));
        QVERIFY(openAndWait(w, model));
        auto *follow = w.findChild<QComboBox *>("Follow");
        QVERIFY(follow);
        QCOMPARE(follow->currentText(), QString("A"));
        QVERIFY(chooseInCombo(follow, "B"));
        // The body the snapshots say is followed, once it is `id` (or after 5 s).
        auto follows = [&](const QString &id) {
            return QTest::qWaitFor(
                [&] {
                    const auto s = w.viewport()->currentScene();
                    return s && QString::fromStdString(s->trackBodyId) == id;
                },
                5000);
        };
        QVERIFY(follows("B"));
        for (const char *action : {"Restart", "Apply", "Reload"}) {
            QVERIFY2(triggerAndWaitForLoad(w, action), action);
            QCOMPARE(follow->currentText(), QString("B"));
            QVERIFY(follows("B"));
            QVERIFY(w.viewport()->camera().tracking == render::Tracking::FollowX);
        }
        QVERIFY(removeLine(w, "<BODY ID=\"B\""));
        QVERIFY(triggerAndWaitForLoad(w, "Apply"));
        QCOMPARE(follow->currentText(), QString("A"));
        QVERIFY(removeLine(w, "<BODY ID=\"A\""));
        QVERIFY(triggerAndWaitForLoad(w, "Apply"));
        QCOMPARE(follow->currentText(), QString("(none)"));
        QVERIFY(w.viewport()->camera().tracking == render::Tracking::None);
        auto discard = answerQuestion(QMessageBox::Discard);
        QVERIFY(openAndWait(w, kExample));
        QCOMPARE(follow->currentText(), QString("Pelvis"));
    }

    // Item 8: the Follow box is as wide as the longest body ID.
    void followBoxShowsWholeNames()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = dir.filePath("three.xml");
        QVERIFY(writeFile(model, kThreeBodies));
        QVERIFY(openAndWait(w, model));
        auto *follow = w.findChild<QComboBox *>("Follow");
        QTest::qWait(100);
        const int needed = follow->fontMetrics().horizontalAdvance("RightDistalPhalanxOfTheHallux");
        QVERIFY2(follow->width() > needed,
                 qPrintable(QString("%1 px for %2 px of text").arg(follow->width()).arg(needed)));
        QVERIFY(openAndWait(w, kExample));
    }

    // Item 8: the 3D cursor's message has the status bar's width to itself; the run's readout
    // is shown at the same time, elsewhere.
    void cursorMessageIsNotCoveredByTheReadout()
    {
        MainWindow &w = *m_window;
        Viewport *v = w.viewport();
        QVERIFY(QTest::qWaitFor([&] { return v->currentScene() != nullptr; }, 5000));
        std::optional<QPoint> onBody;
        for (int y = 5; y < v->height() && !onBody; y += 4)
            for (int x = 5; x < v->width() && !onBody; x += 4)
                if (v->pickAt(QPointF(x, y)))
                    onBody = QPoint(x, y);
        QVERIFY(onBody);
        QTest::mouseClick(v, Qt::LeftButton, Qt::ShiftModifier, *onBody);
        const QString message = w.statusBar()->currentMessage();
        QVERIFY2(message.startsWith("3D cursor: world ("), qPrintable(message));
        auto *readout = w.findChild<QLabel *>("Readout");
        QVERIFY(readout && readout->isVisible());
        QVERIFY(!w.statusBar()->isAncestorOf(readout));
        int permanent = 0;
        for (QWidget *child : w.statusBar()->findChildren<QWidget *>(Qt::FindDirectChildrenOnly))
            if (child->isVisible() && child->objectName() == "FramesPerSecond")
                permanent += child->width();
        QVERIFY(w.statusBar()->fontMetrics().horizontalAdvance(message) + permanent + 20 <=
                w.statusBar()->width());
    }

    // Item 8: the window opens at the size and place it was closed at.
    void windowSizeIsRestored()
    {
        {
            MainWindow first;
            first.show();
            QVERIFY(QTest::qWaitForWindowExposed(&first));
            first.resize(900, 640);
            QVERIFY(QTest::qWaitFor([&] { return first.size() == QSize(900, 640); }, 2000));
            QVERIFY(first.close());
        }
        MainWindow second;
        second.show();
        QVERIFY(QTest::qWaitForWindowExposed(&second));
        QCOMPARE(second.size(), QSize(900, 640));
    }

    // Item 8: Edit ▸ Find finds text in the editor (Return, then Find Next), round the end.
    void editorFindsText()
    {
        MainWindow &w = *m_window;
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QVERIFY(trigger(w, "Find…"));
        auto *field = w.findChild<QLineEdit *>("FindText");
        QVERIFY(field && field->isVisible());
        QVERIFY(QTest::qWaitFor([&] { return field->hasFocus(); }, 2000));
        const QString text = w.editor()->toPlainText();
        const QString word = "LeftKneeExtensor";
        const qsizetype first = text.indexOf(word), second = text.indexOf(word, first + 1);
        QVERIFY(first >= 0 && second > first);
        w.editor()->moveCursor(QTextCursor::Start);
        QTest::keyClicks(field, word);
        QTest::keyClick(field, Qt::Key_Return);
        QCOMPARE(w.editor()->textCursor().selectedText(), word);
        QCOMPARE(qsizetype(w.editor()->textCursor().selectionStart()), first);
        QVERIFY(trigger(w, "Find Next"));
        QCOMPARE(qsizetype(w.editor()->textCursor().selectionStart()), second);
        w.editor()->moveCursor(QTextCursor::End);
        QVERIFY(trigger(w, "Find Next"));
        QCOMPARE(qsizetype(w.editor()->textCursor().selectionStart()), first);
        QTest::keyClick(field, Qt::Key_Escape);
        QVERIFY(!field->isVisible());
    }

    // Item 8: the editor wraps long lines, and Edit ▸ Wrap Lines turns it off and on.
    void editorWrapsLines()
    {
        MainWindow &w = *m_window;
        QCOMPARE(w.editor()->lineWrapMode(), QPlainTextEdit::WidgetWidth);
        QAction *wrap = findAction(w, "Wrap Lines");
        QVERIFY(wrap && wrap->isChecked());
        // Some line of the hopper is wider than the editor: it takes several lines on screen.
        int longest = 0;
        for (QTextBlock b = w.editor()->document()->begin(); b.isValid(); b = b.next())
            longest = std::max(longest, b.layout()->lineCount());
        QVERIFY(longest > 1);
        wrap->trigger();
        QCOMPARE(w.editor()->lineWrapMode(), QPlainTextEdit::NoWrap);
        wrap->trigger();
        QCOMPARE(w.editor()->lineWrapMode(), QPlainTextEdit::WidgetWidth);
    }

    // Item 8: a failed Apply says the editor's text failed; a good one with unsaved text says
    // that it ran unsaved text.
    void applySaysWhatItApplied()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = copyOf(dir.path(), kExample, "model.xml");
        QVERIFY(openAndWait(w, model));
        QVERIFY(editInEditor(w, "IntegrationStepSize=\"1e-4\"", "IntegrationStepSize=\"1e-4x\""));
        QVERIFY(triggerAndWaitForLoad(w, "Apply", false));
        const QString failed = w.statusList()->item(0)->text();
        QVERIFY2(failed.contains("editor's text") && !failed.contains("could not be opened"),
                 qPrintable(failed));
        QVERIFY(trigger(w, "Undo"));
        QVERIFY(editInEditor(w, "TimeLimit=\"3\"", "TimeLimit=\"2\""));
        QVERIFY(triggerAndWaitForLoad(w, "Apply"));
        QCOMPARE(w.modelInfo().timeLimit, 2.0);
        QVERIFY2(w.statusList()->item(0)->text().contains("unsaved"),
                 qPrintable(w.statusList()->item(0)->text()));
        QVERIFY(readFile(model).contains("TimeLimit=\"3\""));
        auto discard = answerQuestion(QMessageBox::Discard);
        QVERIFY(openAndWait(w, kExample));
    }

    // Item 8: About names the libraries and their versions.
    void aboutNamesTheLibraries()
    {
        MainWindow &w = *m_window;
        QString text;
        auto answered = answerQuestion(QMessageBox::Ok, &text);
        QVERIFY(trigger(w, "About GaitSym"));
        QVERIFY(*answered);
        for (const char *name : {"Qt 6.", "ODE 0.16", "Eigen 3.4", "assimp 5."})
            QVERIFY2(text.contains(name), qPrintable(text));
    }

    // Item 8: `gaitsym-gui --help` answers without a display.
    void helpNeedsNoDisplay()
    {
        QProcess process;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char *name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
            env.remove(name);
        process.setProcessEnvironment(env);
        process.start(GAITSYM_GUI_EXECUTABLE, {"--help"});
        QVERIFY(process.waitForFinished(20000));
        QCOMPARE(process.exitStatus(), QProcess::NormalExit);
        QCOMPARE(process.exitCode(), 0);
        const QString out = QString::fromUtf8(process.readAllStandardOutput());
        QVERIFY2(out.contains("--run-steps") && out.contains("--screenshot"), qPrintable(out));
    }

    // Item 8: the 3D cursor is at least a few pixels across wherever the camera is.
    void cursorIsBigEnoughToSee()
    {
        MainWindow &w = *m_window;
        Viewport *v = w.viewport();
        QVERIFY(trigger(w, "Frame the Model"));
        QTest::qWait(100);
        std::optional<QPoint> onBody;
        for (int y = 5; y < v->height() && !onBody; y += 4)
            for (int x = 5; x < v->width() && !onBody; x += 4)
                if (v->pickAt(QPointF(x, y)))
                    onBody = QPoint(x, y);
        QVERIFY(onBody);
        QTest::mouseClick(v, Qt::LeftButton, Qt::ShiftModifier, *onBody);
        QVERIFY(v->cursorPosition());
        const QImage with = v->grabFramebuffer();
        const auto cursor = v->style().cursorPosition;
        v->style().cursorPosition.reset();
        const QImage without = v->grabFramebuffer();
        v->style().cursorPosition = cursor;
        long long differing = 0;
        for (int y = 0; y < with.height(); ++y)
            for (int x = 0; x < with.width(); ++x)
                differing += with.pixel(x, y) != without.pixel(x, y);
        // A disc of 8 device pixels' radius covers about 200 pixels.
        QVERIFY2(differing >= 120, qPrintable(QString("%1 pixels").arg(differing)));
    }

    // Item 8: body opacity in the preferences makes the bodies translucent (their meshes and
    // placeholder boxes), and is kept.
    void bodyOpacityFromThePreferences()
    {
        MainWindow &w = *m_window;
        Viewport *v = w.viewport();
        QVERIFY(trigger(w, "Frame the Model"));
        QTest::qWait(100);
        const QImage opaque = v->grabFramebuffer();
        auto setOpacity = [](int percent) {
            return [percent](QDialog *dialog) {
                if (auto *slider = dialog->findChild<QSlider *>("Bodyopacity"))
                    slider->setValue(percent);
            };
        };
        QVERIFY(changePreferences(w, setOpacity(30)));
        QCOMPARE(w.preferences().bodyOpacity, 0.3);
        QVERIFY(std::abs(v->style().body.a - 0.3f) < 1e-6f);
        QCOMPARE(QSettings().value("BodyOpacity").toDouble(), 0.3);
        const QImage translucent = v->grabFramebuffer();
        long long differing = 0;
        for (int y = 0; y < opaque.height(); y += 2)
            for (int x = 0; x < opaque.width(); x += 2)
                differing += opaque.pixel(x, y) != translucent.pixel(x, y);
        QVERIFY(differing > 100);
        // Meshes hidden: the placeholder boxes are translucent too (drawn after the opaque).
        QAction *meshes = findAction(w, "Meshes");
        meshes->trigger();
        QVERIFY(!v->style().showMeshes);
        const QImage boxes = v->grabFramebuffer();
        QVERIFY(changePreferences(w, setOpacity(100)));
        const QImage opaqueBoxes = v->grabFramebuffer();
        meshes->trigger();
        QVERIFY(boxes != opaqueBoxes);
        QCOMPARE(v->style().body.a, 1.0f);
    }

    // Item 8: frames per second in the status bar while running, gone when paused.
    void framesPerSecondWhileRunning()
    {
        MainWindow &w = *m_window;
        auto *fps = w.findChild<QLabel *>("FramesPerSecond");
        QVERIFY(fps);
        QVERIFY(triggerAndWaitForLoad(w, "Restart"));
        QAction *realTime = findAction(w, "Real Time");
        realTime->trigger();
        const int drawn = w.viewport()->framesDrawn();
        QVERIFY(trigger(w, "Run"));
        QVERIFY(QTest::qWaitFor(
            [&] { return fps->text().contains(QRegularExpression("^[0-9]+\\.[0-9] fps$")); },
            5000));
        QTest::qWait(1200);
        const double shown = fps->text().split(' ').first().toDouble();
        const int frames = w.viewport()->framesDrawn() - drawn;
        QVERIFY(trigger(w, "Pause"));
        QVERIFY(QTest::qWaitFor([&] { return !w.lastStatus().running; }, 5000));
        realTime->trigger();
        QVERIFY2(shown > 0 && shown <= frames, qPrintable(fps->text()));
        QVERIFY(QTest::qWaitFor([&] { return fps->text().isEmpty(); }, 2000));
    }

    // The status window names the corrections in force and lists notes apart: a model without
    // Corrections (GaitSym 2014's numbers) with a cylinder wrap gets the wrap-reaction note.
    void statusWindowShowsTheCorrectionsAndNotes()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        QFile f(dir.filePath("wrap.xml"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        // The plausibility checks this small model would trip are silenced in it.
        f.write(R"xml(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false" IgnoreWarnings="implausible-density undriven-muscles"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false"
 BMR="0" TimeLimit="1" DistanceTravelledBodyID="Arm" FitnessType="DistanceTravelled"/>
<BODY ID="Arm" Mass="1" MOI="0.01 0.01 0.01 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<MUSCLE ID="Wrap" Type="MinettiAlexander" Strap="CylinderWrap" OriginBodyID="World"
 Origin="World -0.3 0 1.2" InsertionBodyID="Arm" Insertion="Arm 0.3 0 0" CylinderBodyID="World"
 CylinderPosition="World 0 -0.2 1" CylinderRadius="0.1" CylinderAxis="World 1 0 0" PCA="0.001"
 FibreLength="0.1" ForcePerUnitArea="300000" VMaxFactor="10" ActivationK="0.17"/>
</GAITSYMODE>
)xml");
        f.close();
        QVERIFY(openAndWait(w, f.fileName()));
        const QString headline = w.statusList()->item(0)->text();
        QVERIFY2(headline.contains("1 bodies, 0 warning(s), 1 note(s); corrections: none"),
                 qPrintable(headline));
        QCOMPARE(w.statusList()->count(), 2);
        QVERIFY2(w.statusList()->item(1)->text().contains(
                     "wrap.xml:9:1: note: MUSCLE \"Wrap\": GaitSym 2014's computation is used"),
                 qPrintable(w.statusList()->item(1)->text()));
        QVERIFY(openAndWait(w, kExample));
        QVERIFY(
            w.statusList()->item(0)->text().contains("0 note(s); corrections: mac-start-fibre"));
    }

    // The plausibility checks show in the status window, and a click on one goes to its
    // element's line.
    void statusWindowShowsPlausibilityWarnings()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        // Each body of kThreeBodies is 1 kg with moments of 0.02 kg m^2: the ellipsoid with
        // them has semi-axes of sqrt(0.05) m and a density of 21.4 kg/m^3.
        QVERIFY(writeFile(dir.filePath("light.xml"), kThreeBodies));
        QVERIFY(openAndWait(w, dir.filePath("light.xml")));
        int found = -1;
        for (int i = 0; i < w.statusList()->count(); ++i)
            if (w.statusList()->item(i)->text().contains("BODY \"B\" attribute MOI") &&
                w.statusList()->item(i)->text().endsWith("[implausible-density]"))
                found = i;
        QVERIFY(found > 0);
        QVERIFY(w.statusList()->item(found)->text().contains("a density of 21.35"));
        QVERIFY(w.statusList()->item(0)->text().contains("3 warning(s)"));
        QListWidgetItem *item = w.statusList()->item(found);
        w.statusList()->scrollToItem(item);
        QTest::mouseClick(w.statusList()->viewport(), Qt::LeftButton, {},
                          w.statusList()->visualItemRect(item).center());
        QTRY_COMPARE(w.editor()->textCursor().blockNumber() + 1, 10); // B's line
        // Edit ▸ Ignore Warning in This Model adds its name to IOCONTROL, in one undo step, and
        // applies the text: the warnings are gone, and the file is untouched until Save.
        QVERIFY(triggerAndWaitForLoad(w, "Ignore Warning in This Model"));
        const QString edited = w.editor()->toPlainText();
        QString expected = kThreeBodies;
        expected.replace("<IOCONTROL OldStyleInputs", "<IOCONTROL IgnoreWarnings=\"implausible-density\" OldStyleInputs");
        QCOMPARE(edited, expected);
        QVERIFY(w.statusList()->item(0)->text().contains("0 warning(s)"));
        QVERIFY(w.document()->isModified());
        QCOMPARE(readFile(dir.filePath("light.xml")), QByteArray(kThreeBodies));
        QVERIFY(trigger(w, "Undo"));
        QCOMPARE(w.editor()->toPlainText(), QString(kThreeBodies));
        QVERIFY(trigger(w, "Redo"));
        QCOMPARE(w.editor()->toPlainText(), expected);
        QVERIFY(trigger(w, "Save"));
        QCOMPARE(readFile(dir.filePath("light.xml")), expected.toUtf8());
        // Silenced in the model.
        QByteArray quiet = kThreeBodies;
        quiet.replace("OldStyleInputs=\"false\"",
                      "OldStyleInputs=\"false\" IgnoreWarnings=\"implausible-density\"");
        QVERIFY(writeFile(dir.filePath("quiet.xml"), quiet));
        QVERIFY(openAndWait(w, dir.filePath("quiet.xml")));
        QVERIFY(w.statusList()->item(0)->text().contains("0 warning(s)"));
        QVERIFY(openAndWait(w, kExample));
    }

    // A model's own output files: shown in the status window, written into the output folder
    // (the model's folder, or Output Selection's), and refused through Open and Run when they
    // would leave it, with the command line's message.
    void modelNamedOutputsStayInTheOutputFolder()
    {
        MainWindow &w = *m_window;
        QTemporaryDir root;
        QVERIFY(QDir(root.path()).mkpath("work/out"));
        const QString work = root.path() + "/work";
        auto modelNaming = [](const QString &file) {
            QString text = kThreeBodies;
            text.replace("TimeLimit=\"0\"", "TimeLimit=\"0.01\" OutputModelStateFilename=\"" +
                                                 file + "\" OutputModelStateAtTime=\"0.005\"");
            return text.toUtf8();
        };
        auto listing = [&] {
            QStringList names;
            QDirIterator it(root.path(), QDir::AllEntries | QDir::NoDotAndDotDot,
                            QDirIterator::Subdirectories);
            while (it.hasNext())
                names << QDir(root.path()).relativeFilePath(it.next());
            names.sort();
            return names;
        };
        auto statusText = [&] {
            QStringList lines;
            for (int i = 0; i < w.statusList()->count(); ++i)
                lines << w.statusList()->item(i)->text();
            return lines.join('\n');
        };
        QVERIFY(writeFile(work + "/good.xml", modelNaming("state.xml")));
        QVERIFY(writeFile(work + "/bad.xml", modelNaming("../state.xml")));

        // Allowed: the status window says what the model asks to write, and where.
        QVERIFY(openAndWait(w, work + "/good.xml"));
        QVERIFY2(statusText().contains("note: GLOBAL attribute OutputModelStateFilename: this "
                                       "model asks to write state.xml at t = 0.005 s, in " +
                                       QDir(work).canonicalPath()),
                 qPrintable(statusText()));
        QVERIFY(trigger(w, "Run"));
        QVERIFY(waitUntilEnded(w));
        QVERIFY(QFile::exists(work + "/state.xml"));

        // Output Selection's folder is the one folder for dumps and the model's own files.
        auto answered = whenModal([&](QWidget *modal) {
            auto *folder = modal->findChild<QLineEdit *>();
            auto *buttons = modal->findChild<QDialogButtonBox *>();
            if (!folder || !buttons) {
                modal->close();
                return;
            }
            folder->setText(work + "/out");
            QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
        });
        QVERIFY(triggerAndWaitForLoad(w, "Output Selection…"));
        QVERIFY(*answered);
        QVERIFY(statusText().contains("state.xml at t = 0.005 s, in " +
                                      QDir(work + "/out").canonicalPath()));
        QVERIFY(trigger(w, "Run"));
        QVERIFY(waitUntilEnded(w));
        QVERIFY(QFile::exists(work + "/out/state.xml"));

        // Refused: Open says why, with the command line's message, and Run writes nothing.
        const QStringList before = listing();
        QVERIFY(openAndWait(w, work + "/bad.xml", false));
        const QRegularExpression refusal(
            "bad\\.xml:\\d+:\\d+: error: GLOBAL attribute OutputModelStateFilename: "
            "\"\\.\\./state\\.xml\" leaves the output folder through \\.\\.: a model file may "
            "only name files inside the output folder " +
            QRegularExpression::escape(QDir(work).canonicalPath()));
        QVERIFY2(refusal.match(statusText()).hasMatch(), qPrintable(statusText()));
        QVERIFY(statusText().contains("could not be opened"));
        QVERIFY(trigger(w, "Run"));
        QTest::qWait(500);
        QCOMPARE(listing(), before);
        QVERIFY(!QFile::exists(root.path() + "/state.xml"));
        QVERIFY(openAndWait(w, kExample));
    }
};

int runWindowTests(int argc, char **argv)
{
    TestWindow test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_window.moc"
