// SPDX-License-Identifier: GPL-3.0-or-later
// gaitsym-gui's window driven through its real widgets under Xvfb: opening, running, stepping,
// restarting, failed opens, the editor, the file watcher, drag and drop, views, following a
// body, the viewport's picture against the offscreen renderer's, the 3D cursor and the live
// plot.
#include "GuiTestSupport.h"
#include "ImageCompare.h"
#include "MainWindow.h"
#include "MovieWriter.h"
#include "OffscreenRenderer.h"
#include "PlotDock.h"
#include "ViewControl.h"

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTimer>
#include <QValueAxis>

using namespace gaitsym;
using namespace gaitsym::gui;
using namespace gaitsym::gui::test;

namespace {

const QString kExample = GAITSYM_RESOURCE_DIR "/examples/walker/hopper.xml";

QString copyOf(const QTemporaryDir &dir, const QString &source, const QString &name)
{
    const QString path = dir.filePath(name);
    QFile::remove(path);
    QFile::copy(source, path);
    QFile(path).setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return path;
}

// A model of one body, "Box", with a 0.2 × 0.1 × 0.3 box mesh, at (0.3, 0.1, 0.5) turned 30°
// about Y, without gravity or floor, written into the folder.
QString writeBoxModel(const QTemporaryDir &dir)
{
    QFile obj(dir.filePath("box.obj"));
    if (!obj.open(QIODevice::WriteOnly))
        return {};
    // Vertex index = 1 + x + 2y + 4z; faces anticlockwise seen from outside.
    QByteArray text;
    for (int i = 0; i < 8; ++i)
        text += QByteArray("v ") + (i & 1 ? "0.1" : "-0.1") + (i & 2 ? " 0.05" : " -0.05") +
                (i & 4 ? " 0.15" : " -0.15") + "\n";
    text += "f 2 4 8 6\nf 1 5 7 3\nf 3 7 8 4\nf 1 2 6 5\nf 5 6 8 7\nf 1 3 4 2\n";
    obj.write(text);
    obj.close();
    QFile model(dir.filePath("box.xml"));
    if (!model.open(QIODevice::WriteOnly))
        return {};
    model.write(R"xml(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 0" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10"
        ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false"
        BMR="0" TimeLimit="0" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
        DistanceTravelledBodyID="Box" FitnessType="DistanceTravelled"/>
<BODY ID="Box" Mass="1" MOI="0.02 0.02 0.02 0 0 0" Position="0.3 0.1 0.5"
      Quaternion="0.965925826289068 0 0.258819045102521 0" LinearVelocity="0 0 0"
      AngularVelocity="0 0 0" GraphicFile="box.obj"/>
</GAITSYMODE>
)xml");
    return model.fileName();
}

// The world point of the box's front face (local y = −0.05, facing −Y) that the tests pick.
const Eigen::Vector3d kBoxPosition(0.3, 0.1, 0.5);
const Eigen::Quaterniond kBoxOrientation(0.965925826289068, 0, 0.258819045102521, 0);
const Eigen::Vector3d kPickedLocal(0.03, -0.05, 0.04);

// Parses the clipboard's "BodyID x y z".
bool clipboardPoint(QString &bodyId, Eigen::Vector3d &point)
{
    const QStringList parts = QGuiApplication::clipboard()->text().split(' ');
    if (parts.size() != 4)
        return false;
    bodyId = parts[0];
    bool ok[3];
    point = {parts[1].toDouble(&ok[0]), parts[2].toDouble(&ok[1]), parts[3].toDouble(&ok[2])};
    return ok[0] && ok[1] && ok[2];
}

} // namespace

class TestGui : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;

    bool waitForSteps(MainWindow &w, long long steps)
    {
        (void)QTest::qWaitFor(
            [&] {
                return (w.lastStatus().steps == steps || w.lastStatus().ended) &&
                       !w.lastStatus().running;
            },
            60000);
        return w.lastStatus().steps == steps;
    }

private slots:
    void initTestCase()
    {
        m_window = std::make_unique<MainWindow>();
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(openAndWait(*m_window, kExample));
        QVERIFY2(m_window->viewport()->glError().isEmpty(),
                 qPrintable(m_window->viewport()->glError()));
    }

    void cleanupTestCase() { m_window.reset(); }

    // Open the example, ten Step Frames of 100 steps: the time is 1000 h.
    void runThousandSteps()
    {
        MainWindow &w = *m_window;
        QVERIFY(trigger(w, "Restart"));
        QVERIFY(waitForSteps(w, 0));
        for (int i = 1; i <= 10; ++i) {
            QVERIFY(trigger(w, "Step Frame"));
            QVERIFY(waitForSteps(w, 100 * i));
        }
        QVERIFY(std::abs(w.lastStatus().time - 1000 * 1e-4) < 1e-9);
        QVERIFY(w.viewport()->framesDrawn() > 0);
    }

    // Run, pause, one step: exactly one more step.
    void pauseThenStepOnce()
    {
        // From the start, and paused as soon as it runs: a fast machine running flat out
        // would otherwise reach the hopper's 3 s time limit before the pause arrives.
        MainWindow &w = *m_window;
        QVERIFY(trigger(w, "Restart"));
        QVERIFY(waitForSteps(w, 0));
        QVERIFY(trigger(w, "Run"));
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().running && w.lastStatus().steps > 0; },
                                10000));
        QVERIFY(trigger(w, "Pause"));
        QVERIFY(QTest::qWaitFor([&] { return !w.lastStatus().running; }, 10000));
        QVERIFY2(!w.lastStatus().ended, qPrintable(w.lastStatus().endReason));
        const long long before = w.lastStatus().steps;
        QVERIFY(before > 0);
        QVERIFY(trigger(w, "Step"));
        QVERIFY(waitForSteps(w, before + 1));
        QTest::qWait(200);
        QCOMPARE(w.lastStatus().steps, before + 1);
    }

    void restartReturnsToZero()
    {
        MainWindow &w = *m_window;
        QVERIFY(w.lastStatus().steps > 0);
        QVERIFY(trigger(w, "Restart"));
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().steps == 0; }, 10000));
        QCOMPARE(w.lastStatus().time, 0.0);
    }

    // A malformed file: its diagnostics, with line numbers, in the status window, and the
    // previous model still shown and running.
    void malformedFileKeepsThePreviousModel()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        QFile bad(dir.filePath("bad.xml"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("<?xml version=\"1.0\"?>\n<GAITSYMODE>\n<BODY ID=\"B\" Mass=\"x\"/>\n"
                  "</GAITSYMODE>\n");
        bad.close();
        QVERIFY(openAndWait(w, bad.fileName(), false));
        bool located = false;
        for (int i = 0; i < w.statusList()->count(); ++i)
            located |= w.statusList()->item(i)->text().contains("bad.xml:3:");
        QVERIFY(located);
        QCOMPARE(w.currentFile(), QFileInfo(kExample).absoluteFilePath());
        QVERIFY(w.viewport()->currentScene());
        QCOMPARE(w.viewport()->currentScene()->bodies.size(), size_t(5));
        const long long before = w.lastStatus().steps;
        QVERIFY(trigger(w, "Step Frame"));
        QVERIFY(waitForSteps(w, before + 100));
        // A missing file and a folder are said to be so.
        QVERIFY(openAndWait(w, dir.filePath("nothere.xml"), false));
        QVERIFY(w.statusList()->item(1)->text().contains("does not exist"));
        QVERIFY(openAndWait(w, dir.path(), false));
        QVERIFY(w.statusList()->item(1)->text().contains("folder"));
        // A file over the size limit (sparse: nothing is written) is refused without reading it.
        QFile huge(dir.filePath("huge.xml"));
        QVERIFY(huge.open(QIODevice::WriteOnly));
        QVERIFY(huge.resize(300LL * 1024 * 1024));
        huge.close();
        QVERIFY(openAndWait(w, huge.fileName(), false));
        QVERIFY2(w.statusList()->item(1)->text().contains("over the limit of"),
                 qPrintable(w.statusList()->item(1)->text()));
    }

    // Loading happens on the simulation thread, and the GUI thread handles its events while a
    // slow model (the chimpanzee: a long file and 13 meshes) loads.
    void loadingIsOffTheGuiThread()
    {
        MainWindow &w = *m_window;
        QVERIFY(w.workerThread() != QThread::currentThread());
        QVERIFY(w.workerThread()->isRunning());
        const QString chimp = GAITSYM_SHARED_DIR "/models/chimpanzee/model.xml";
        if (!QFile::exists(chimp))
            QSKIP("the chimpanzee model is not there");
        const int loads = w.loadsCompleted();
        bool timerFired = false, loadedFirst = false;
        QTimer::singleShot(0, this, [&] {
            timerFired = true;
            loadedFirst = w.loadsCompleted() > loads;
        });
        QVERIFY(openThroughMenu(w, chimp));
        QVERIFY(QTest::qWaitFor([&] { return w.loadsCompleted() > loads; }, 60000));
        QVERIFY(timerFired);
        QVERIFY(!loadedFirst);
        QCOMPARE(w.modelInfo().bodies.size(), 13);
        QVERIFY(openAndWait(w, kExample));
    }

    void openRecentListsTheLastFiles()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString a = copyOf(dir, kExample, "a.xml"), b = copyOf(dir, kExample, "b.xml");
        QVERIFY(openAndWait(w, a));
        QVERIFY(openAndWait(w, b));
        const QStringList recent = w.recentFiles();
        QVERIFY(recent.size() >= 2);
        QCOMPARE(recent[0], QFileInfo(b).absoluteFilePath());
        QCOMPARE(recent[1], QFileInfo(a).absoluteFilePath());
        QVERIFY(openAndWait(w, kExample));
    }

    // Edit a value, Apply: the model changes and the camera stays; a diagnostic click puts
    // the cursor on its line.
    void editorApplyAndDiagnosticClick()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        QVERIFY(openAndWait(w, copyOf(dir, kExample, "edit.xml")));
        w.viewport()->camera().azimuthDegrees = 33;
        QString text = w.editor()->toPlainText();
        QVERIFY(text.contains("TimeLimit=\"3\""));
        text.replace("TimeLimit=\"3\"", "TimeLimit=\"0.5\"");
        w.editor()->setPlainText(text);
        const int loads = w.loadsCompleted();
        QVERIFY(trigger(w, "Apply"));
        QVERIFY(QTest::qWaitFor([&] { return w.loadsCompleted() > loads; }, 20000));
        QCOMPARE(w.modelInfo().timeLimit, 0.5);
        QCOMPARE(w.viewport()->camera().azimuthDegrees, 33.0);

        // Break GLOBAL's step size and apply: the error names its line; clicking it moves the
        // cursor there.
        QStringList lines = w.editor()->toPlainText().split('\n');
        const qsizetype line = lines.indexOf(QRegularExpression(".*IntegrationStepSize=.*"));
        QVERIFY(line > 0);
        lines[line].replace("IntegrationStepSize=\"1e-4\"", "IntegrationStepSize=\"1e-4x\"");
        w.editor()->setPlainText(lines.join('\n'));
        const int fails = w.loadsFailed();
        QVERIFY(trigger(w, "Apply"));
        QVERIFY(QTest::qWaitFor([&] { return w.loadsFailed() > fails; }, 20000));
        QListWidgetItem *error = nullptr;
        for (int i = 0; i < w.statusList()->count(); ++i)
            if (w.statusList()->item(i)->text().contains(QString("edit.xml:%1:").arg(line + 1)))
                error = w.statusList()->item(i);
        QVERIFY(error);
        w.editor()->moveCursor(QTextCursor::Start);
        const QRect rect = w.statusList()->visualItemRect(error);
        QTest::mouseClick(w.statusList()->viewport(), Qt::LeftButton, {}, rect.center());
        QCOMPARE(w.editor()->textCursor().blockNumber(), int(line));
        // The gutter numbers the lines: wide enough for the last line's number.
        QVERIFY(w.editor()->gutterWidth() >= w.editor()->fontMetrics().horizontalAdvance(
                                                 QString::number(w.editor()->blockCount())));
        QVERIFY(openAndWait(w, kExample));
    }

    // Saving writes the file; a change on disk from another program offers a reload.
    void saveAndFileWatcher()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString path = copyOf(dir, kExample, "watched.xml");
        QVERIFY(openAndWait(w, path));
        w.editor()->setPlainText(w.editor()->toPlainText() + "<!-- saved -->\n");
        QVERIFY(trigger(w, "Save"));
        QFile saved(path);
        QVERIFY(saved.open(QIODevice::ReadOnly));
        QVERIFY(saved.readAll().endsWith("<!-- saved -->\n"));
        saved.close();
        QTest::qWait(300);
        QVERIFY(!w.reloadBanner()->isVisible());
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::Append));
            f.write("<!-- changed elsewhere -->\n");
        }
        QVERIFY(QTest::qWaitFor([&] { return w.reloadBanner()->isVisible(); }, 5000));
        QVERIFY(openAndWait(w, kExample));
    }

    void dragAndDropOpens()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString path = copyOf(dir, kExample, "dropped.xml");
        QMimeData data;
        data.setUrls({QUrl::fromLocalFile(path)});
        const int loads = w.loadsCompleted();
        QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &data, Qt::LeftButton, {});
        QApplication::sendEvent(&w, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &data, Qt::LeftButton, {});
        QApplication::sendEvent(&w, &drop);
        QVERIFY(QTest::qWaitFor([&] { return w.loadsCompleted() > loads; }, 20000));
        QCOMPARE(w.currentFile(), QFileInfo(path).absoluteFilePath());
        QVERIFY(openAndWait(w, kExample));
    }

    void reloadKeepsTheCamera()
    {
        MainWindow &w = *m_window;
        w.viewport()->camera().azimuthDegrees = 47;
        w.viewport()->camera().distance = 3.25;
        const int loads = w.loadsCompleted();
        QVERIFY(trigger(w, "Reload"));
        QVERIFY(QTest::qWaitFor([&] { return w.loadsCompleted() > loads; }, 20000));
        QTest::qWait(100);
        QCOMPARE(w.viewport()->camera().azimuthDegrees, 47.0);
        QCOMPARE(w.viewport()->camera().distance, 3.25);
    }

    // Front, right and top put the eye on +X, −Y and +Z of the target.
    void viewsPutTheCameraWhereTheySay()
    {
        MainWindow &w = *m_window;
        render::Camera &c = w.viewport()->camera();
        QVERIFY(trigger(w, "Front"));
        Eigen::Vector3d d = (c.eye() - c.target).normalized();
        QVERIFY((d - Eigen::Vector3d::UnitX()).norm() < 1e-9);
        QVERIFY(trigger(w, "Right"));
        d = (c.eye() - c.target).normalized();
        QVERIFY((d + Eigen::Vector3d::UnitY()).norm() < 1e-9);
        QVERIFY(trigger(w, "Top"));
        d = (c.eye() - c.target).normalized();
        QVERIFY((d - Eigen::Vector3d::UnitZ()).norm() < 1e-9);
        QVERIFY(trigger(w, "Right"));
    }

    // The View dock's discs (GaitSym 2014's ViewControlWidget): a click snaps to the nearest
    // of the 114 presets and the eye goes there; outside the discs nothing changes.
    void viewDiscsPutTheCameraWhereTheySay()
    {
        MainWindow &w = *m_window;
        ViewControl *vc = w.viewControl();
        QVERIFY(vc && vc->isVisible());
        render::Camera &c = w.viewport()->camera();
        auto eyeDirection = [&] { return Eigen::Vector3d((c.eye() - c.target).normalized()); };
        auto click = [&](const Eigen::Vector3d &on) {
            const auto p = vc->pointOf(on);
            QVERIFY(p);
            QTest::mouseClick(vc, Qt::LeftButton, {}, p->toPoint());
        };
        // The side disc's centre is the side view (eye on −Y), its right edge the front view
        // (eye on +X); the top disc's centre is the top view.
        QVERIFY(trigger(w, "Front"));
        click({0, -1, 0});
        QVERIFY((eyeDirection() - Eigen::Vector3d(0, -1, 0)).norm() < 1e-9);
        click({0.999, -0.04, 0});
        QVERIFY((eyeDirection() - Eigen::Vector3d(1, 0, 0)).norm() < 1e-9);
        click({0, 0, 1});
        QVERIFY((eyeDirection() - Eigen::Vector3d(0, 0, 1)).norm() < 1e-9);
        QVERIFY((c.up() - Eigen::Vector3d(0, 1, 0)).norm() < 1e-9);
        // 30° up from the side, a little to the front: snaps to the 22.5° ring, 22.5° round.
        const double el = 30 * std::numbers::pi / 180, az = 20 * std::numbers::pi / 180;
        click({std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)});
        QVERIFY(std::abs(c.elevationDegrees - 22.5) < 1e-9);
        QVERIFY(std::abs(c.azimuthDegrees - 22.5) < 1e-9);
        // Outside both discs: no change.
        const double before = c.azimuthDegrees;
        QTest::mouseClick(vc, Qt::LeftButton, {}, QPoint(1, 1));
        QCOMPARE(c.azimuthDegrees, before);
        QVERIFY(!vc->presetAt(QPointF(1, 1)));
        // A click marks the preset it chose; the menu's views move the mark too.
        QVERIFY(std::abs(std::asin(vc->currentDirection().z()) * 180 / std::numbers::pi - 22.5) <
                1e-9);
        QVERIFY(trigger(w, "Right"));
        QVERIFY((vc->currentDirection() - Eigen::Vector3d(0, -1, 0)).norm() < 1e-9);
        QVERIFY(trigger(w, "Top"));
        QVERIFY((vc->currentDirection() - Eigen::Vector3d(0, 0, 1)).norm() < 1e-9);
        QVERIFY(trigger(w, "Right"));
    }

    // Every dock closed by its button comes back from View ▸ Panels (the layout is kept
    // across runs, so a closed dock would otherwise stay closed for good).
    void closedPanelsComeBackFromTheViewMenu()
    {
        MainWindow &w = *m_window;
        QMenu *panels = nullptr;
        for (QAction *a : w.menuBar()->actions())
            if (a->text() == "&View")
                for (QAction *b : a->menu()->actions())
                    if (b->text() == "&Panels")
                        panels = b->menu();
        QVERIFY(panels);
        // The Pose dock opens hidden, until Model ▸ Pose… shows it.
        QVERIFY(trigger(w, "Pose…"));
        // So does the Optimisation dock, until a folder is opened or its Panels entry shows it.
        for (QAction *a : panels->actions())
            if (a->text() == "Optimisation" && !a->isChecked())
                a->trigger();
        const QList<QDockWidget *> docks = w.findChildren<QDockWidget *>();
        QCOMPARE(docks.size(), 7); // Status, Model file, Elements, Plot, View, Pose, Optimisation
        QCOMPARE(panels->actions().size(), docks.size());
        for (QDockWidget *dock : docks) {
            QVERIFY(dock->isVisible());
            dock->close();
            QVERIFY(!dock->isVisible());
            QAction *toggle = nullptr;
            for (QAction *a : panels->actions())
                if (a->text() == dock->windowTitle())
                    toggle = a;
            QVERIFY2(toggle, qPrintable(dock->windowTitle()));
            QVERIFY(!toggle->isChecked());
            toggle->trigger();
            QVERIFY(dock->isVisible());
        }
    }

    // Two mesh files make a model with two bodies that runs.
    void newFromGeometry()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        for (const char *name : {"left.obj", "right.obj"}) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(
                "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
        }
        const int loads = w.loadsCompleted();
        const QStringList meshes{dir.filePath("left.obj"), dir.filePath("right.obj")};
        const FileNamePrompts real = fileNamePrompts();
        fileNamePrompts().openFileNames = [meshes](QWidget *, const QString &, const QString &,
                                                   const QString &) { return meshes; };
        // The import's dialog, as it comes.
        auto imported = answerMeshImport();
        QVERIFY(trigger(w, "New from Geometry…"));
        fileNamePrompts() = real;
        QVERIFY(*imported);
        QVERIFY(QTest::qWaitFor([&] { return w.loadsCompleted() > loads; }, 20000));
        // Each body named after its mesh.
        QCOMPARE(w.modelInfo().bodies, QStringList({"left", "right"}));
        QVERIFY(w.viewport()->currentScene()->bodies.at(0).mesh);
        QVERIFY(w.currentFile().endsWith("/left.xml"));
        // The model names today's corrections one by one; the status window says so.
        QVERIFY2(w.editor()->toPlainText().contains(
                     "Corrections=\"mac-start-fibre mac-pmech-sign mae-first-step ugm-heat "
                     "pid-restart pid-target-interpolated wrap-reaction mac-serial-strain "
                     "global-first\""),
                 qPrintable(w.editor()->toPlainText()));
        QVERIFY2(w.statusList()->item(0)->text().contains(
                     "corrections: mac-start-fibre, mac-pmech-sign, mae-first-step"),
                 qPrintable(w.statusList()->item(0)->text()));
        QVERIFY(trigger(w, "Step Frame"));
        QVERIFY(waitForSteps(w, 100));
        answerQuestion(QMessageBox::Discard); // the imported bodies are not saved
        QVERIFY(openAndWait(w, kExample));
    }

    // A preference set in the dialog survives a restart of the application.
    void preferencesSurviveARestart()
    {
        MainWindow &w = *m_window;
        bool found = false;
        QVERIFY(changePreferences(w, [&](QDialog *d) {
            auto *radius = d->findChild<QDoubleSpinBox *>("Muscleradius(m)");
            auto *stride = d->findChild<QSpinBox *>("Stepsbetweendisplayedframes");
            found = radius && stride;
            if (found) {
                radius->setValue(0.0123);
                stride->setValue(37);
            }
        }));
        QVERIFY(found);
        QCOMPARE(w.viewport()->style().strapRadius, 0.0123);
        MainWindow again;
        QCOMPARE(again.preferences().strapRadius, 0.0123);
        QCOMPARE(again.viewport()->style().strapRadius, 0.0123);
        QCOMPARE(again.preferences().stride, 37);
        // The defaults again for the other tests.
        QVERIFY(changePreferences(w, [](QDialog *d) {
            QTest::mouseClick(
                d->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::RestoreDefaults),
                Qt::LeftButton);
        }));
        QCOMPARE(w.preferences().stride, 100);
    }

    // Record Frames: one PNG every 1/fps of simulated time, at the preferences' size, into
    // the preferences' frames folder; a run of 0.1 s gives frames at 0, 1/30, 2/30 and 3/30 s.
    void recordFramesWritesTheExpectedNumber()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString frames = dir.filePath("frames");
        QVERIFY(changePreferences(w, [&](QDialog *d) {
            d->findChild<QSpinBox *>("Imagewidth")->setValue(160);
            d->findChild<QSpinBox *>("Imageheight")->setValue(120);
            d->findChild<QDoubleSpinBox *>("Recordingframespersimulatedsecond")->setValue(30);
            d->findChild<QLineEdit *>("Framesfolder")->setText(frames);
        }));
        QVERIFY(setTimeLimit(w, 0.1));
        QVERIFY(trigger(w, "Restart"));
        QVERIFY(QTest::qWaitFor([&] { return w.modelInfo().timeLimit == 0.1; }, 10000));
        QVERIFY(trigger(w, "Record Frames"));
        QVERIFY(trigger(w, "Run"));
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().ended; }, 20000));
        QVERIFY(QTest::qWaitFor([&] { return w.recordedFrames() == 4; }, 20000));
        QVERIFY(trigger(w, "Record Frames"));
        const QStringList files = QDir(frames).entryList({"*.png"});
        QCOMPARE(files.size(), 4);
        QCOMPARE(QImage(dir.filePath("frames/frame000003.png")).size(), QSize(160, 120));
        QVERIFY(changePreferences(w, [](QDialog *d) {
            QTest::mouseClick(
                d->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::RestoreDefaults),
                Qt::LeftButton);
        }));
        QVERIFY(setTimeLimit(w, 0));
        QVERIFY(trigger(w, "Restart"));
        QVERIFY(QTest::qWaitFor([&] { return w.modelInfo().timeLimit == 3; }, 10000));
    }

    // Record Movie… streams the frames to ffmpeg when it is installed, and says how to get it
    // when it is not.
    void recordMovie()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString path = dir.filePath("run.mp4");
        const FileNamePrompts real = fileNamePrompts();
        fileNamePrompts().saveFileName = [path](QWidget *, const QString &, const QString &,
                                                const QString &) { return path; };
        if (render::MovieWriter::findFfmpeg().empty()) {
            QString said;
            auto answered = answerQuestion(QMessageBox::Ok, &said);
            QVERIFY(trigger(w, "Record Movie…"));
            fileNamePrompts() = real;
            QVERIFY(*answered);
            QVERIFY(said.contains("ffmpeg"));
            QVERIFY(!findAction(w, "Record Movie…")->isChecked());
            return;
        }
        QVERIFY(changePreferences(w, [&](QDialog *d) {
            d->findChild<QSpinBox *>("Imagewidth")->setValue(160);
            d->findChild<QSpinBox *>("Imageheight")->setValue(120);
        }));
        QVERIFY(setTimeLimit(w, 0.1));
        QVERIFY(trigger(w, "Restart"));
        QVERIFY(QTest::qWaitFor([&] { return w.modelInfo().timeLimit == 0.1; }, 10000));
        QVERIFY(trigger(w, "Record Movie…"));
        fileNamePrompts() = real;
        QVERIFY(trigger(w, "Run"));
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().ended; }, 20000));
        QVERIFY(QTest::qWaitFor([&] { return w.recordedFrames() == 4; }, 20000));
        QVERIFY(trigger(w, "Record Movie…"));
        QVERIFY2(QTest::qWaitFor([&] { return QFile::exists(path); }, 20000),
                 qPrintable(w.statusBar()->currentMessage()));
        QVERIFY(QFileInfo(path).size() > 0);
        QVERIFY(!QFile::exists(dir.filePath("run.partial.mp4")));
        QVERIFY(changePreferences(w, [](QDialog *d) {
            QTest::mouseClick(
                d->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::RestoreDefaults),
                Qt::LeftButton);
        }));
        QVERIFY(setTimeLimit(w, 0));
        QVERIFY(trigger(w, "Restart"));
        QVERIFY(QTest::qWaitFor([&] { return w.modelInfo().timeLimit == 3; }, 10000));
    }

    // Snapshot… writes the viewport's picture beside the model (SnapshotNNNNN.png, one more
    // than the highest); Save Model State As… writes a model that opens again.
    void snapshotAndModelState()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        QVERIFY(openAndWait(w, copyOf(dir, kExample, "snapped.xml")));
        QVERIFY(trigger(w, "Snapshot…"));
        QVERIFY(QFile::exists(dir.filePath("Snapshot00000.png")));
        QVERIFY(trigger(w, "Snapshot…"));
        const QImage saved(dir.filePath("Snapshot00001.png"));
        QCOMPARE(saved.size(), w.viewport()->grabFramebuffer().size());
        QVERIFY(trigger(w, "Step Frame"));
        QVERIFY(waitForSteps(w, 100));
        const FileNamePrompts real = fileNamePrompts();
        const QString state = dir.filePath("state.xml");
        fileNamePrompts().saveFileName = [state](QWidget *, const QString &, const QString &,
                                                 const QString &) { return state; };
        QVERIFY(trigger(w, "Save Model State As…"));
        fileNamePrompts() = real;
        QVERIFY(openAndWait(w, state));
        QVERIFY(openAndWait(w, kExample));
    }

    // A model whose mesh is missing opens with a located warning in the status window, and
    // About names the libraries.
    void missingMeshIsAWarning()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        QString text;
        {
            QFile f(kExample);
            QVERIFY(f.open(QIODevice::ReadOnly));
            text = QString::fromUtf8(f.readAll());
        }
        const qsizetype at = text.indexOf("<BODY ID=\"Pelvis\"");
        QVERIFY(at > 0);
        text.insert(at + 5, " GraphicFile=\"gone.obj\"");
        const int line = int(text.left(at).count('\n')) + 1;
        QFile f(dir.filePath("meshless.xml"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(text.toUtf8());
        f.close();
        QVERIFY(openAndWait(w, f.fileName()));
        bool found = false;
        for (int i = 0; i < w.statusList()->count(); ++i)
            found |=
                w.statusList()->item(i)->text().contains(QString("meshless.xml:%1:").arg(line)) &&
                w.statusList()->item(i)->text().contains("gone.obj");
        QVERIFY(found);
        QVERIFY(w.aboutText().contains("ODE 0.16"));
        QVERIFY(w.aboutText().contains("assimp 5."));
        QVERIFY(w.aboutText().contains("OpenGL"));
        QVERIFY(openAndWait(w, kExample));
    }

    // The viewport's picture equals the offscreen renderer's of the same scene and camera.
    void viewportMatchesOffscreen()
    {
        MainWindow &w = *m_window;
        const long long before = w.lastStatus().steps;
        QVERIFY(trigger(w, "Step Frame"));
        QVERIFY(waitForSteps(w, before + 100));
        QTest::qWait(300);
        Viewport *v = w.viewport();
        const QImage onScreen = v->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
        std::string error;
        auto offscreen = render::OffscreenRenderer::create(error);
        QVERIFY2(offscreen, error.c_str());
        const QImage drawn = offscreen->render(*v->currentScene(), v->drawnCamera(), v->style(),
                                               onScreen.width(), onScreen.height(), &error);
        QVERIFY2(!drawn.isNull(), error.c_str());
        const long long differing = gaitsym::test::differingPixels(onScreen, drawn);
        QVERIFY2(differing <= gaitsym::test::allowedDifferingPixels(onScreen),
                 qPrintable(QString("%1 of %2 pixels differ")
                                .arg(differing)
                                .arg(onScreen.width() * onScreen.height())));
    }

    // Shift + click at the pixel where the camera shows a known point of the box's front face:
    // the 3D cursor goes there, the status bar gives it in world and body coordinates and
    // the clipboard gets "Box x y z" in body coordinates. A pick lands within the pixel's
    // half-diagonal (in device pixels) of the point, scaled to metres at the face's depth.
    void shiftClickPutsTheCursorOnTheBody()
    {
        MainWindow &w = *m_window;
        QTemporaryDir dir;
        const QString model = writeBoxModel(dir);
        QVERIFY(!model.isEmpty());
        QVERIFY(openAndWait(w, model));
        Viewport *v = w.viewport();
        QVERIFY(QTest::qWaitFor(
            [&] {
                const auto s = v->currentScene();
                return s && s->bodies.size() == 1 && s->bodies[0].id == "Box" && s->bodies[0].mesh;
            },
            10000));
        QTest::qWait(50);
        render::Camera camera;
        render::setRightView(camera); // the eye on −Y, looking along +Y
        camera.target = kBoxPosition;
        camera.distance = 1;
        camera.fieldOfViewDegrees = 30;
        camera.nearClip = 0.01;
        camera.farClip = 100;
        v->setCamera(camera);

        const Eigen::Vector3d world = kBoxPosition + kBoxOrientation * kPickedLocal;
        const double ratio = v->devicePixelRatioF();
        const int width = int(std::lround(v->width() * ratio));
        const int height = int(std::lround(v->height() * ratio));
        const Eigen::Vector2d device = camera.project(world, width, height);
        const QPoint click(int(std::floor(device.x() / ratio)),
                           int(std::floor(device.y() / ratio)));
        // The ray goes through the clicked pixel's centre: at most half a pixel (ratio device
        // pixels) from the point along each picture axis.
        const double depth =
            (world - camera.eye()).dot((camera.target - camera.eye()).normalized());
        const double metresPerPixel = 2 * depth * std::tan(15 * M_PI / 180) / height;
        const double tolerance = std::sqrt(2.0) * 0.5 * ratio * metresPerPixel + 1e-6;

        QGuiApplication::clipboard()->clear();
        QTest::mouseClick(v, Qt::LeftButton, Qt::ShiftModifier, click);
        QVERIFY(v->cursorPosition());
        QCOMPARE(v->cursorBody(), QString("Box"));
        QVERIFY2((*v->cursorPosition() - world).norm() < tolerance,
                 qPrintable(QString("off by %1 m; tolerance %2 m")
                                .arg((*v->cursorPosition() - world).norm())
                                .arg(tolerance)));
        // On the front face: world y = 0.1 − 0.05.
        QVERIFY(std::abs(v->cursorPosition()->y() - 0.05) < 1e-6);

        QString bodyId;
        Eigen::Vector3d local;
        QVERIFY2(clipboardPoint(bodyId, local), qPrintable(QGuiApplication::clipboard()->text()));
        QCOMPARE(bodyId, QString("Box"));
        QVERIFY((local - kPickedLocal).norm() < tolerance);
        QVERIFY(std::abs(local.y() + 0.05) < 1e-6);
        const Eigen::Vector3d expectedLocal =
            kBoxOrientation.conjugate() * (*v->cursorPosition() - kBoxPosition);
        QVERIFY((local - expectedLocal).norm() < 1e-8);
        const QString message = w.statusBar()->currentMessage();
        QVERIFY2(message.contains("world (") && message.contains("Box ("), qPrintable(message));
        QVERIFY(message.contains(QString::number(v->cursorPosition()->x(), 'g', 9)));
        QVERIFY(message.contains(QString::number(local.z(), 'g', 9)));

        // A Shift + click on the background picks nothing and leaves the cursor.
        const Eigen::Vector3d before = *v->cursorPosition();
        const QString clipboard = QGuiApplication::clipboard()->text();
        QTest::mouseClick(v, Qt::LeftButton, Qt::ShiftModifier, QPoint(4, 4));
        QVERIFY(!v->pickAt(QPointF(4, 4)));
        QCOMPARE(*v->cursorPosition(), before);
        QCOMPARE(QGuiApplication::clipboard()->text(), clipboard);
        QVERIFY(w.statusBar()->currentMessage().contains("nothing"));
        // A plain click (an orbit) does not pick either.
        QTest::mouseClick(v, Qt::LeftButton, {}, click);
        QCOMPARE(*v->cursorPosition(), before);
    }

    // X, Y, Z move the cursor by +Nudge (0.005 m) along the world axes, with Shift by −Nudge;
    // S snaps every coordinate to a multiple of Nudge. Each move rewrites the clipboard.
    void keysNudgeAndSnapTheCursor()
    {
        MainWindow &w = *m_window;
        Viewport *v = w.viewport();
        QVERIFY(v->cursorPosition() && v->cursorBody() == "Box");
        QCOMPARE(v->nudge(), 0.005);
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        v->setFocus();
        QVERIFY(QTest::qWaitFor([&] { return v->hasFocus(); }, 2000));
        const Eigen::Vector3d start = *v->cursorPosition();
        auto checkClipboard = [&] {
            QString bodyId;
            Eigen::Vector3d local;
            QVERIFY(clipboardPoint(bodyId, local));
            QCOMPARE(bodyId, QString("Box"));
            const Eigen::Vector3d expected =
                kBoxOrientation.conjugate() * (*v->cursorPosition() - kBoxPosition);
            QVERIFY((local - expected).norm() < 1e-8);
        };
        QTest::keyClick(v, Qt::Key_X);
        QVERIFY((*v->cursorPosition() - (start + Eigen::Vector3d(0.005, 0, 0))).norm() < 1e-15);
        checkClipboard();
        QTest::keyClick(v, Qt::Key_Y, Qt::ShiftModifier);
        QVERIFY((*v->cursorPosition() - (start + Eigen::Vector3d(0.005, -0.005, 0))).norm() <
                1e-15);
        checkClipboard();
        QTest::keyClick(v, Qt::Key_Z);
        QTest::keyClick(v, Qt::Key_Z);
        QTest::keyClick(v, Qt::Key_X, Qt::ControlModifier);
        const Eigen::Vector3d moved = start + Eigen::Vector3d(0, -0.005, 0.01);
        QVERIFY((*v->cursorPosition() - moved).norm() < 1e-15);
        checkClipboard();
        QTest::keyClick(v, Qt::Key_S);
        for (int i = 0; i < 3; ++i) {
            const double c = (*v->cursorPosition())[i];
            QVERIFY(std::abs(c / 0.005 - std::round(c / 0.005)) < 1e-9);
            QVERIFY(std::abs(c - moved[i]) <= 0.0025 + 1e-12);
            QCOMPARE(c, std::round(moved[i] / 0.005) * 0.005);
        }
        checkClipboard();
        QVERIFY(w.statusBar()->currentMessage().contains(
            QString::number(v->cursorPosition()->y(), 'g', 9)));
        QVERIFY(openAndWait(w, kExample));
    }

    // The quantities of the hopper: fitness, time, energies, 5 bodies × X/Y/Z, the 5 hinge
    // angles (4 Hinge, 1 FloatingHinge) and 8 muscles' tension and activation.
    void plotListsTheModelsQuantities()
    {
        MainWindow &w = *m_window;
        if (w.currentFile() != QFileInfo(kExample).absoluteFilePath())
            QVERIFY(openAndWait(w, kExample));
        const QStringList &q = w.modelInfo().quantities;
        QCOMPARE(q.size(), 4 + 15 + 5 + 16);
        for (const char *name :
             {"Fitness", "Time (s)", "Mechanical energy (J)", "Metabolic energy (J)",
              "Pelvis X (m)", "RightShank Z (m)", "LeftKnee angle (rad)", "PelvisWorld angle (rad)",
              "LeftKneeExtensor tension (N)", "RightHipFlexor activation"})
            QVERIFY2(q.contains(name), name);
        QComboBox *box = w.plotDock()->quantityBox();
        QCOMPARE(box->count(), q.size() + 1);
        QCOMPARE(box->itemText(0), QString("(none)"));
        QCOMPARE(w.lastStatus().quantities.size(), q.size());
    }
};

int runWindowTests(int argc, char **argv);  // tst_window.cpp
int runEditingTests(int argc, char **argv); // tst_editing.cpp
int runModelBuildingTests(int argc, char **argv); // tst_modelbuilding.cpp
int runElementTreeTests(int argc, char **argv); // tst_elementtree.cpp
int runConstructionTests(int argc, char **argv); // tst_construction.cpp
int runMirrorTests(int argc, char **argv); // tst_mirror.cpp
int runMarkerTests(int argc, char **argv);       // tst_markers.cpp
int runPosingTests(int argc, char **argv); // tst_posing.cpp
int runWorkedExampleTests(int argc, char **argv); // tst_workedexample.cpp
int runOptimisationTests(int argc, char **argv); // tst_optimisation.cpp

int main(int argc, char **argv)
{
    // Settings of this run only.
    QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    QStandardPaths::setTestModeEnabled(true);
    setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("GaitSymTest");
    QApplication::setApplicationName("tst_gui");
    registerMetaTypes();
    installModalWatchdog();
    // GAITSYM_TEST_CLASS=TestWindow (say) runs that class alone.
    const QString only = qEnvironmentVariable("GAITSYM_TEST_CLASS");
    auto wanted = [&](const char *name) { return only.isEmpty() || only == name; };
    int result = 0;
    if (wanted("TestGui")) {
        TestGui test;
        result |= QTest::qExec(&test, argc, argv);
    }
    if (wanted("TestEditing"))
        result |= runEditingTests(argc, argv);
    if (wanted("TestElementTree"))
        result |= runElementTreeTests(argc, argv);
    if (wanted("TestModelBuilding"))
        result |= runModelBuildingTests(argc, argv);
    if (wanted("TestConstruction"))
        result |= runConstructionTests(argc, argv);
    if (wanted("TestMirror"))
        result |= runMirrorTests(argc, argv);
    if (wanted("TestMarkers"))
        result |= runMarkerTests(argc, argv);
    if (wanted("TestPosing"))
        result |= runPosingTests(argc, argv);
    if (wanted("TestWorkedExample"))
        result |= runWorkedExampleTests(argc, argv);
    if (wanted("TestOptimisation"))
        result |= runOptimisationTests(argc, argv);
    if (wanted("TestWindow"))
        result |= runWindowTests(argc, argv);
    return result;
}

#include "tst_gui.moc"
