// SPDX-License-Identifier: GPL-3.0-or-later
// Joints: each type keeps its constraint and frees what it should, checked against geometry and
// analytic motion.
#include "TestModels.h"
#include "TestRegistry.h"

#include "model/joints/AMotorJoint.h"
#include "model/joints/BallJoint.h"
#include "model/joints/HingeJoint.h"
#include "model/joints/SliderJoint.h"
#include "model/joints/UniversalJoint.h"

#include <QFile>

#include <cmath>
#include <string>
#include <vector>

using namespace gaitsym;
using namespace gaitsym::test;

class TestJoints : public QObject {
    Q_OBJECT

private slots:
    void ballJointKeepsAnchorsTogether()
    {
        // A 3D double pendulum on two ball joints, started off-plane with spin.
        auto sim = load(model(R"(
<BODY ID="Ball" Mass="1" MOI="0.01 0.012 0.004 0.001 0 0" Position="0.2 0.1 0.8" Quaternion="20d 1 1 0"
 LinearVelocity="0 1 0" AngularVelocity="1 -2 3"/>
<JOINT ID="Top" Type="Ball" Body1ID="Ball" Body2ID="World" BallAnchor="World 0 0 1"/>
<BODY ID="Lower" Mass="0.5" MOI="0.005 0.006 0.002 0 0 0" Position="0.4 0.2 0.6" Quaternion="1 0 0 0"
 LinearVelocity="0 -1 0" AngularVelocity="0 0 0"/>
<JOINT ID="Middle" Type="Ball" Body1ID="Lower" Body2ID="Ball" BallAnchor="World 0.3 0.15 0.7"/>
)"));
        QVERIFY(sim);
        auto *top = static_cast<BallJoint *>(sim->joints()[1].get());
        auto *middle = static_cast<BallJoint *>(sim->joints()[0].get());
        QCOMPARE(top->id(), std::string("Top"));
        double worst = 0;
        for (int i = 0; i < 20000; ++i) {
            sim->step();
            worst = std::max(worst, (top->anchor() - top->anchor2()).norm());
            worst = std::max(worst, (middle->anchor() - middle->anchor2()).norm());
        }
        QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
        QVERIFY((top->anchor() - Eigen::Vector3d(0, 0, 1)).norm() < 1e-6);
        // The chain really moved.
        QVERIFY((sim->bodies()[1]->position() - Eigen::Vector3d(0.4, 0.2, 0.6)).norm() > 0.05);
    }

    void floatingHingeTranslatesFreelyAndTurnsOnlyAboutItsAxis()
    {
        // Products of inertia make a free body's spin wander off the Y axis; the joint stops that
        // but leaves the fall and drift of the centre of mass untouched.
        auto sim = load(model(R"(
<BODY ID="Ball" Mass="3" MOI="0.3 0.2 0.25 0.05 0.02 -0.04" Position="0 0 10" Quaternion="1 0 0 0"
 LinearVelocity="1 0.5 3" AngularVelocity="0 4 0"/>
<JOINT ID="Sky" Type="FloatingHinge" Body1ID="Ball" Body2ID="World" FloatingHingeAxis="World 0 1 0"/>
)"));
        QVERIFY(sim);
        const Body &b = *sim->bodies()[0];
        const double h = 1e-4;
        double worstAngle = 0;
        long long n = 0;
        for (; n < 50000; ++n) {
            sim->step();
            const Eigen::Vector3d y = b.orientation().normalized() * Eigen::Vector3d::UnitY();
            worstAngle = std::max(worstAngle, std::acos(std::clamp(y.y(), -1.0, 1.0)));
        }
        QVERIFY2(worstAngle < 1e-4, qPrintable(QString::number(worstAngle)));
        const double t = n * h;
        const Eigen::Vector3d expected(1 * t, 0.5 * t, 10 + 3 * t - 0.5 * 9.81 * t * (t + h));
        QVERIFY2((b.position() - expected).norm() < 1e-6,
                 qPrintable(QString::number((b.position() - expected).norm())));
        // It still spins about Y.
        QVERIFY(std::abs(b.angularVelocity().y()) > 1.0);
    }

    void hingeStopsHold()
    {
        auto sim = load(model(R"(
<BODY ID="Ball" Mass="2" MOI="0.2 0.2 0.01 0 0 0" Quaternion="1 0 0 0" Position="0 0 0.5"
 LinearVelocity="0 0 0" AngularVelocity="0 20 0"/>
<JOINT ID="Pivot" Type="Hinge" Body1ID="Ball" Body2ID="World" HingeAnchor="World 0 0 1"
 HingeAxis="World 0 1 0" ParamLoStop="-17.1887d" ParamHiStop="0.3"/>
)"));
        QVERIFY(sim);
        auto *hinge = static_cast<HingeJoint *>(sim->joints()[0].get());
        double lo = 0, hi = 0;
        for (int i = 0; i < 20000; ++i) {
            sim->step();
            lo = std::min(lo, hinge->angle());
            hi = std::max(hi, hinge->angle());
        }
        // Pushed hard against both stops (20 rad/s would pass 0.3 rad in 15 ms), it stays
        // within a small overshoot of them.
        QVERIFY2(hi > 0.28 && hi < 0.32, qPrintable(QString::number(hi)));
        QVERIFY2(lo < -0.28 && lo > -0.32, qPrintable(QString::number(lo)));
    }

    void stopTorqueWindowIsAMovingMeanCostingMemoryOnlyForTheStepsRun()
    {
        // An arm resting on its hinge's high stop: gravity presses it there, so the stop holds a
        // steady torque. A window of 1e8 steps used to be allocated whole (800 MB; 2e9 steps,
        // 16 GB): now memory grows with the steps run. Steps before the start count as 0.
        auto arm = [](const char *window) {
            return model(std::string(R"xml(
<BODY ID="Ball" Mass="2" MOI="0.01 0.02 0.02 0 0 0" Quaternion="1 0 0 0" Position="0.3 0 1"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Pivot" Type="Hinge" Body1ID="Ball" Body2ID="World" HingeAnchor="World 0 0 1"
 HingeAxis="World 0 1 0" ParamLoStop="-1" ParamHiStop="0" LoStopTorqueLimit="-1e6"
 HiStopTorqueLimit="1e6" StopTorqueWindow=")xml") +
                         window + "\"/>\n");
        };
        auto residentKilobytes = [] {
            QFile status("/proc/self/status");
            if (!status.open(QIODevice::ReadOnly))
                return 0LL;
            for (const QByteArray &line : status.readAll().split('\n'))
                if (line.startsWith("VmRSS:"))
                    return line.mid(6).trimmed().split(' ')[0].toLongLong();
            return 0LL;
        };
        for (const char *window : {"4", "100000000"}) {
            const long long before = residentKilobytes();
            auto sim = load(arm(window));
            QVERIFY(sim);
            auto *hinge = static_cast<HingeJoint *>(sim->joints()[0].get());
            const double size = std::stod(window);
            std::vector<double> torques;
            for (int i = 0; i < 200; ++i) {
                sim->step();
                torques.push_back(hinge->axisTorque());
                double sum = 0;
                for (size_t k = torques.size() > size ? torques.size() - size_t(size) : 0;
                     k < torques.size(); ++k)
                    sum += torques[k];
                QVERIFY(std::abs(hinge->meanAxisTorque() - sum / size) <=
                        1e-12 * std::max(1.0, std::abs(sum / size)));
            }
            // The stop's torque balances gravity's 2 × 9.81 × 0.3 N m.
            QVERIFY2(std::abs(std::abs(torques.back()) - 2 * 9.81 * 0.3) < 0.05,
                     qPrintable(QString::number(torques.back())));
            QVERIFY2(residentKilobytes() - before < 50000,
                     qPrintable(QString("%1 kB").arg(residentKilobytes() - before)));
        }
    }

    void hingeStopsAreRelativeToTheStartAngleReference()
    {
        auto sim = load(model(R"(
<BODY ID="Ball" Mass="2" MOI="0.2 0.2 0.01 0 0 0" Quaternion="1 0 0 0" Position="0 0 0.5"
 LinearVelocity="0 0 0" AngularVelocity="0 5 0"/>
<JOINT ID="Pivot" Type="Hinge" Body1ID="Ball" Body2ID="World" HingeAnchor="World 0 0 1"
 HingeAxis="World 0 1 0" StartAngleReference="1" ParamLoStop="0.5" ParamHiStop="1.2"/>
)"));
        QVERIFY(sim);
        auto *hinge = static_cast<HingeJoint *>(sim->joints()[0].get());
        QCOMPARE(hinge->angle(), 1.0);
        double hi = 1;
        for (int i = 0; i < 5000; ++i) {
            sim->step();
            hi = std::max(hi, hinge->angle());
        }
        QVERIFY2(hi > 1.18 && hi < 1.22, qPrintable(QString::number(hi)));
    }

    void sliderStopsHoldAndReferenceShiftsDistance()
    {
        auto sim = load(model(R"(
<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Quaternion="1 0 0 0" Position="0 0 1"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Rail" Type="Slider" Body1ID="Ball" Body2ID="World" SliderAxis="World 0 0 1"
 StartDistanceReference="2" ParamLoStop="1.9" ParamHiStop="3"/>
)"));
        QVERIFY(sim);
        auto *slider = static_cast<SliderJoint *>(sim->joints()[0].get());
        QCOMPARE(slider->distance(), 2.0);
        for (int i = 0; i < 20000; ++i)
            sim->step();
        // Falls 0.1 m onto the low stop and rests there.
        QVERIFY2(std::abs(slider->distance() - 1.9) < 1e-3,
                 qPrintable(QString::number(slider->distance(), 'g', 17)));
        QVERIFY(std::abs(sim->bodies()[0]->position().z() - 0.9) < 1e-3);
        QVERIFY(std::abs(sim->bodies()[0]->position().x()) < 1e-9);
    }

    void amotorWithZeroTargetVelocityBrakesAtMaxTorque()
    {
        // A spinning body in zero gravity; the motor applies at most 0.5 N m to stop it:
        // ω(t) = ω0 − τ t / I until it stops.
        auto sim = load(model(R"(
<BODY ID="Ball" Mass="1" MOI="0.2 0.2 0.1 0 0 0" Quaternion="1 0 0 0" Position="0 0 1"
 LinearVelocity="0 0 0" AngularVelocity="0 0 10"/>
<JOINT ID="Brake" Type="AMotor" Body1ID="Ball" Body2ID="World" Axis="World 0 0 1"
 MaxTorque="0.5" TargetVelocity="0"/>
)",
                              globalElement("", "0 0 0")));
        QVERIFY(sim);
        const Body &b = *sim->bodies()[0];
        run(*sim, 10000);
        const double expected = 10 - 0.5 * 1.0 / 0.1;
        QVERIFY2(std::abs(b.angularVelocity().z() - expected) < 0.01 * expected,
                 qPrintable(QString::number(b.angularVelocity().z(), 'g', 17)));
        run(*sim, 15000); // stops at t = 2 s and stays stopped
        QVERIFY(std::abs(b.angularVelocity().z()) < 1e-6);
    }

    void amotorStopsHold()
    {
        auto sim = load(model(R"(
<BODY ID="Ball" Mass="1" MOI="0.2 0.2 0.1 0 0 0" Quaternion="1 0 0 0" Position="0 0 1"
 LinearVelocity="0 0 0" AngularVelocity="0 0 3"/>
<JOINT ID="Limit" Type="AMotor" Body1ID="Ball" Body2ID="World" Axis="World 0 0 1"
 ParamLoStop="-0.4" ParamHiStop="0.4"/>
)",
                              globalElement("", "0 0 0")));
        QVERIFY(sim);
        auto *motor = static_cast<AMotorJoint *>(sim->joints()[0].get());
        double hi = 0;
        for (int i = 0; i < 10000; ++i) {
            sim->step();
            hi = std::max(hi, motor->angle());
        }
        QVERIFY2(hi > 0.38 && hi < 0.43, qPrintable(QString::number(hi)));
    }

    void universalJointKeepsAxesPerpendicularAndTurnsAboutBoth()
    {
        auto sim = load(model(R"(
<BODY ID="Ball" Mass="1" MOI="0.02 0.02 0.005 0 0 0" Quaternion="1 0 0 0" Position="0 0 0.7"
 LinearVelocity="-0.9 0.6 0" AngularVelocity="2 3 0"/>
<JOINT ID="Cross" Type="Universal" Body1ID="Ball" Body2ID="World" UniversalAnchor="World 0 0 1"
 UniversalAxis1="World 1 0 0" UniversalAxis2="World 0 1 0"/>
)"));
        QVERIFY(sim);
        auto *u = static_cast<UniversalJoint *>(sim->joints()[0].get());
        double worstDot = 0, max1 = 0, max2 = 0, worstTwist = 0;
        const Body &b = *sim->bodies()[0];
        for (int i = 0; i < 20000; ++i) {
            sim->step();
            worstDot = std::max(worstDot, std::abs(u->axis1().dot(u->axis2())));
            max1 = std::max(max1, std::abs(dJointGetUniversalAngle1(u->odeJoint())));
            max2 = std::max(max2, std::abs(dJointGetUniversalAngle2(u->odeJoint())));
            // No rotation about the third axis: the body's X stays perpendicular to world Y.
            const Eigen::Vector3d x = b.orientation().normalized() * Eigen::Vector3d::UnitX();
            worstTwist = std::max(worstTwist, std::abs(x.y()));
        }
        QVERIFY2(worstDot < 1e-6, qPrintable(QString::number(worstDot)));
        QVERIFY(max1 > 0.1);
        QVERIFY(max2 > 0.1);
        QVERIFY2(worstTwist < 1e-6, qPrintable(QString::number(worstTwist)));
    }
};

GAITSYM_REGISTER_TEST(TestJoints)
#include "tst_joints.moc"
