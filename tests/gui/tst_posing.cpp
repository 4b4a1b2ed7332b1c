// SPDX-License-Identifier: GPL-3.0-or-later
// Model ▸ Pose… (app/gui/construction/Posing.h), driven as a user drives it: the panel opened
// from the menu, a value typed into a joint's box, the posed bodies and muscles drawn without
// simulating, "Use this pose as the start" clicked, and the text's new values as one undo step.
#include "GuiTestSupport.h"
#include "MainWindow.h"

#include "config/ModelDescription.h"
#include "config/ModelReferences.h"
#include "config/XmlReader.h"
#include "model/joints/HingeJoint.h"
#include "sim/Simulation.h"

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace gaitsym;
using namespace gaitsym::gui;
using namespace gaitsym::gui::test;

namespace {

const QString kTwoBody = GAITSYM_TESTS_DIR "/gui/data/two-body-hinge.xml";

void discardUnsaved(MainWindow &w)
{
    if (w.document()->isModified())
        answerQuestion(QMessageBox::Discard);
}

// The drawn body's centre, once a frame has come.
std::optional<Eigen::Vector3d> drawnBody(MainWindow &w, const std::string &id)
{
    if (auto scene = w.viewport()->currentScene())
        for (const auto &b : scene->bodies)
            if (b.id == id)
                return b.pose.position;
    return std::nullopt;
}

// The drawn muscle's last path point (its insertion).
std::optional<Eigen::Vector3d> drawnInsertion(MainWindow &w, const std::string &id)
{
    if (auto scene = w.viewport()->currentScene())
        for (const auto &m : scene->muscles)
            if (m.id == id && !m.path.empty())
                return m.path.back();
    return std::nullopt;
}

QPushButton *buttonNamed(QWidget *in, const QString &text)
{
    for (QPushButton *b : in->findChildren<QPushButton *>())
        if (b->text() == text)
            return b;
    return nullptr;
}

// Types a value into the box as a user does: focus, select all, type, Return.
void typeInto(QDoubleSpinBox *box, const QString &text)
{
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
}

} // namespace

class TestPosing : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;
    QString m_model;

    QDockWidget *poseDock() { return m_window->findChild<QDockWidget *>("PoseDock"); }

private slots:
    void initTestCase()
    {
        m_model = m_dir.filePath("two-body-hinge.xml");
        QVERIFY(QFile::copy(kTwoBody, m_model));
        m_window = std::make_unique<MainWindow>();
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    }

    void cleanupTestCase()
    {
        // Destroyed, the window asks nothing: a question's answer set up here would be left
        // waiting for the next test class's first message box.
        m_window->editor()->document()->setModified(false);
        m_window.reset();
    }

    // The knee's slider moved to −30° moves the shank and the muscle in the view (nothing runs), and
    // "Use this pose as the start" writes the shank's place and the knee's StartAngleReference
    // as one undo step; the model then loads with the knee at −30°.
    void kneeSliderPoseBecomesTheStart()
    {
        MainWindow &w = *m_window;
        QVERIFY(openAndWait(w, m_model));
        const QString before = w.editor()->toPlainText();
        QVERIFY(trigger(w, "Pose…"));
        QDockWidget *dock = poseDock();
        QVERIFY(dock);
        QVERIFY(QTest::qWaitFor([&] { return dock->isVisible(); }, 5000));
        QVERIFY(dock->findChild<QLabel *>("PoseAbout")->text().contains("Thigh stays fixed"));
        auto *slider = dock->findChild<QSlider *>("PoseSlider:Knee");
        auto *box = dock->findChild<QDoubleSpinBox *>("PoseValue:Knee");
        QVERIFY(slider && box);
        // The knee's stops, in degrees: -2 and 0.2 radians.
        QVERIFY(std::abs(box->minimum() - (-2 / M_PI * 180)) < 1e-3);
        QVERIFY(std::abs(box->maximum() - (0.2 / M_PI * 180)) < 1e-3);

        const Eigen::Vector3d shankAtStart(0, 0, 0.35);
        QVERIFY(QTest::qWaitFor([&] { return drawnBody(w, "Shank") == shankAtStart; }, 10000));
        const auto insertionAtStart = drawnInsertion(w, "Extensor");
        QVERIFY(insertionAtStart);
        // The knee's slider by its keys, as a user drags it: 30 pages of a degree down.
        slider->setFocus();
        for (int page = 0; page < 30; ++page)
            QTest::keyClick(slider, Qt::Key_PageDown);
        QCOMPARE(slider->value(), -300); // tenths of a degree
        QVERIFY(std::abs(box->value() + 30) < 1e-12);
        // The knee's Body2 turns the other way to the angle: +30° about y, about the anchor.
        const Eigen::Vector3d anchor(0, 0, 0.575);
        const Eigen::Vector3d posed =
            anchor +
            Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitY()) * (shankAtStart - anchor);
        QVERIFY(QTest::qWaitFor(
            [&] {
                auto at = drawnBody(w, "Shank");
                return at && (*at - posed).norm() < 1e-9;
            },
            10000));
        const auto insertionPosed = drawnInsertion(w, "Extensor");
        QVERIFY(insertionPosed && (*insertionPosed - *insertionAtStart).norm() > 0.01);
        QCOMPARE(w.lastStatus().time, 0.0); // nothing simulated

        // Use it: one named step, then applied.
        QPushButton *use = buttonNamed(dock, "Use this pose as the start");
        QVERIFY(use);
        const int loads = loadsEnded(w);
        QTest::mouseClick(use, Qt::LeftButton);
        QVERIFY(
            QTest::qWaitFor([&] { return loadsEnded(w) > loads && w.loadsPending() == 0; }, 30000));
        const double angle = attributeOf(w, "JOINT", "Knee", "StartAngleReference").toDouble();
        QVERIFY(std::abs(angle + 30 * M_PI / 180) < 1e-12);
        const QStringList position = attributeOf(w, "BODY", "Shank", "Position").split(' ');
        QCOMPARE(position.size(), 4);
        QCOMPARE(position[0], QString("World"));
        QVERIFY(std::abs(position[1].toDouble() - posed.x()) < 1e-12);
        QVERIFY(std::abs(position[3].toDouble() - posed.z()) < 1e-12);
        QCOMPARE(attributeOf(w, "BODY", "Thigh", "Position"), QString("0 0 0.8"));
        QVERIFY(attributeOf(w, "GEOM", "Foot", "Position") != "0 0 0.15"); // rides with Shank
        QCOMPARE(w.modelInfo().bodies.size(), 2);

        // The text loads with the knee at −30° at t = 0.
        const ModelDescription d =
            parseModelText(w.editor()->toPlainText().toStdString(), "posed.xml", ParseOptions());
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        Simulation sim(d, {});
        for (const auto &j : sim.joints())
            QVERIFY(std::abs(static_cast<const HingeJoint *>(j.get())->angle() + 30 * M_PI / 180) <
                    1e-9);
        // The panel now starts from the new start.
        QVERIFY(QTest::qWaitFor(
            [&] {
                auto *b = dock->findChild<QDoubleSpinBox *>("PoseValue:Knee");
                return b && std::abs(b->value() + 30) < 1e-9;
            },
            10000));

        // One undo step takes it all back.
        QVERIFY(findAction(w, "Undo Use Pose as Start"));
        QVERIFY(trigger(w, "Undo Use Pose as Start"));
        QCOMPARE(w.editor()->toPlainText(), before);
    }

    // A model that has run is posed from its start: it goes back to t = 0 first.
    void aModelThatRanIsPosedAtTimeZero()
    {
        MainWindow &w = *m_window;
        discardUnsaved(w);
        QVERIFY(openAndWait(w, m_model));
        QVERIFY(trigger(w, "Step"));
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().steps == 1; }, 10000));
        QVERIFY(trigger(w, "Pose…"));
        auto *box = poseDock()->findChild<QDoubleSpinBox *>("PoseValue:Knee");
        QVERIFY(box);
        typeInto(box, "-20");
        const Eigen::Vector3d anchor(0, 0, 0.575);
        const Eigen::Vector3d posed =
            anchor + Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                         (Eigen::Vector3d(0, 0, 0.35) - anchor);
        QVERIFY(QTest::qWaitFor(
            [&] {
                auto at = drawnBody(w, "Shank");
                return w.lastStatus().steps == 0 && at && (*at - posed).norm() < 1e-9;
            },
            10000));
        QCOMPARE(box->value(), -20.0);
    }

    // With changes that are not applied, the command says so and changes nothing.
    void unappliedTextIsRefused()
    {
        MainWindow &w = *m_window;
        discardUnsaved(w);
        QVERIFY(openAndWait(w, m_model));
        QVERIFY(trigger(w, "Pose…"));
        QDockWidget *dock = poseDock();
        auto *box = dock->findChild<QDoubleSpinBox *>("PoseValue:Knee");
        auto *slider = dock->findChild<QSlider *>("PoseSlider:Knee");
        QVERIFY(box && slider);
        // The same model opened again keeps the pose the last test left: Reset puts it back.
        QTest::mouseClick(buttonNamed(dock, "Reset"), Qt::LeftButton);
        QCOMPARE(slider->value(), 0);
        // The slider by its keys: Page Down is a degree (ten steps of a tenth).
        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_PageDown);
        QCOMPARE(slider->value(), -10);
        QVERIFY(std::abs(box->value() + 1) < 1e-9);
        typeInto(box, "-10");
        w.editor()->appendPlainText("<!-- typed -->");
        const QString typed = w.editor()->toPlainText();
        QTest::mouseClick(buttonNamed(dock, "Use this pose as the start"), Qt::LeftButton);
        QCOMPARE(w.editor()->toPlainText(), typed);
        QVERIFY(dock->findChild<QLabel *>("PoseStatus")->text().contains("not applied"));
        // Reset puts the knee back.
        QTest::mouseClick(buttonNamed(dock, "Reset"), Qt::LeftButton);
        QCOMPARE(box->value(), 0.0);
        QCOMPARE(slider->value(), 0);
    }
};

int runPosingTests(int argc, char **argv)
{
    TestPosing test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_posing.moc"
