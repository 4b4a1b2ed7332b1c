// SPDX-License-Identifier: GPL-3.0-or-later
// Measuring: data targets and kinematic-match scores, Torque and SwingClearanceAbort
// reporters, the PIDTargetMatch controller and kinematics files, against hand-worked numbers.
#include "TestModels.h"
#include "TestRegistry.h"

#include "io/KinematicsFile.h"
#include "model/reporters/SwingClearanceAbortReporter.h"
#include "model/reporters/TorqueReporter.h"

#include <QTemporaryDir>

#include <cmath>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

// A body falling from z = 10 under gravity (free fall: z(t) = 10 − ½ g t (t + h)).
std::string fallingBody(const std::string &targets, const std::string &fitness = "KinematicMatch")
{
    return model(R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 10" Quaternion="1 0 0 0"
 LinearVelocity="1 0 0" AngularVelocity="0 0 2"/>
)" + targets,
                 globalElement("", "0 0 -9.81", "1e-3", fitness));
}

double zAt(double t, double h = 1e-3) { return 10 - 0.5 * 9.81 * t * (t + h); }


} // namespace

class TestMeasuring : public QObject {
    Q_OBJECT

private slots:
    void scalarTargetScoresLinearAndSquare()
    {
        // Targets at 0.1 s and 0.2 s on the falling body's height; matched on the state before
        // the step at those times.
        auto sim = load(fallingBody(R"(<DATATARGET ID="Height" Type="Scalar" TargetID="Ball" DataType="ZP"
 Intercept="2" Slope="3" TargetTimes="0.1 0.2" TargetValues="9.9 9.7"/>
<DATATARGET ID="HeightSquared" Type="Scalar" TargetID="Ball" DataType="ZP" MatchType="Square"
 Intercept="1" Slope="10" TargetTimes="0.1 0.2" TargetValues="9.9 9.7"/>
)"));
        QVERIFY(sim);
        run(*sim, 300);
        const double z1 = zAt(0.1), z2 = zAt(0.2);
        const double linear = (2 - 3 * std::abs(9.9 - z1)) + (2 - 3 * std::abs(9.7 - z2));
        const double square = (1 - 10 * (9.9 - z1) * (9.9 - z1)) + (1 - 10 * (9.7 - z2) * (9.7 - z2));
        QVERIFY2(std::abs(sim->fitness() - (linear + square)) < 1e-6,
                 qPrintable(QString("%1 vs %2").arg(sim->fitness(), 0, 'g', 15).arg(linear + square)));
        QVERIFY(std::abs(sim->dataTargets()[0]->totalScore() - linear) < 1e-6);
        QVERIFY(std::abs(sim->dataTargets()[1]->totalScore() - square) < 1e-6);
    }

    void miniMaxTakesTheWorstTargetAtEachTime()
    {
        auto sim = load(fallingBody(R"(<DATATARGET ID="A" TargetID="Ball" DataType="ZP" TargetTimes="0.1 0.2" TargetValues="9.9 9.7"/>
<DATATARGET ID="B" TargetID="Ball" DataType="XP" TargetTimes="0.1" TargetValues="0.3"/>
)",
                                    "KinematicMatchMiniMax"));
        QVERIFY(sim);
        run(*sim, 300);
        // At 0.1 s the worse of A and B; at 0.2 s only A.
        const double a1 = 1 - std::abs(9.9 - zAt(0.1)), b1 = 1 - std::abs(0.3 - 0.1);
        const double a2 = 1 - std::abs(9.7 - zAt(0.2));
        QVERIFY(std::abs(sim->fitness() - (std::min(a1, b1) + a2)) < 1e-6);
    }

    void vectorTargetIsADistanceAndQuaternionAnAngle()
    {
        auto sim = load(fallingBody(R"(<DATATARGET ID="Where" Type="Vector" TargetID="Ball" Intercept="0" Slope="1"
 TargetTimes="0.5" TargetValues="0.5 0.3 9"/>
<DATATARGET ID="Turn" Type="Quaternion" TargetID="Ball" Intercept="0" Slope="1"
 TargetTimes="0.5" TargetValues="0d 0 0 1"/>
)"));
        QVERIFY(sim);
        run(*sim, 600);
        // At t = 0.5: x = 0.5, z = zAt(0.5); the body has turned 2 rad/s × 0.5 s = 1 rad.
        const double distance = std::hypot(0.3, zAt(0.5) - 9);
        QVERIFY(std::abs(sim->dataTargets()[1]->totalScore() + distance) < 1e-6);
        QVERIFY2(std::abs(sim->dataTargets()[0]->totalScore() + 1.0) < 1e-6,
                 qPrintable(QString::number(sim->dataTargets()[0]->totalScore(), 'g', 15)));
    }

    void abortThresholdEndsTheRunAtTheFirstBadMatch()
    {
        auto sim = load(fallingBody(R"(<DATATARGET ID="Height" TargetID="Ball" DataType="ZP" AbortThreshold="0.5"
 TargetTimes="0.1 0.2 0.3" TargetValues="9.95 9.8 7"/>
)"));
        QVERIFY(sim);
        const long long steps = runToEnd(*sim);
        QCOMPARE(sim->endReason(), std::string("Failed due to DataTarget abort"));
        // The 0.3 s target is 1.4 m off: matched before the step at t = 0.3 (step 301).
        QCOMPARE(steps, 301LL);
    }

    void torqueReporterMomentArmIsThePerpendicularDistance()
    {
        // A muscle from (0, 0, 0.3) on the fixed Base to the forearm 0.1 m from the elbow axis
        // (along Y through the origin of the base frame at (0, 0, 1)). Its moment arm about the
        // hinge axis is the distance from the axis to the muscle's line.
        // The last case has no driver: the moment arm needs no force.
        for (const auto &[angle, driven] : {std::pair{0.0, true}, std::pair{0.4, true},
                                            std::pair{-0.5, true}, std::pair{0.4, false}}) {
            const double c = std::cos(angle), s = std::sin(angle);
            char text[4096];
            std::snprintf(text, sizeof text, R"(<BODY ID="Ball" Mass="5" MOI="0.05 0.05 0.05 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Weld" Type="Fixed" Body1ID="Ball" Body2ID="World"/>
<BODY ID="Arm" Mass="1" MOI="0.001 0.01 0.01 0 0 0" Position="%.17g 0 %.17g" Quaternion="%.17gr 0 -1 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Elbow" Type="Hinge" Body1ID="Arm" Body2ID="Ball" HingeAnchor="World 0 0 1" HingeAxis="World 0 1 0"/>
<MUSCLE ID="Flexor" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Ball" Origin="Ball 0 0 0.3"
 InsertionBodyID="Arm" Insertion="Arm -0.05 0 0" PCA="0.001" FibreLength="0.2" ForcePerUnitArea="300000"
 VMaxFactor="8" ActivationK="0.17"/>
%s<REPORTER ID="Moment" Type="Torque" BodyID="Arm" MuscleID="Flexor" PivotPoint="World 0 0 1" Axis="World 0 1 0"/>
)",
                          0.15 * c, 1 + 0.15 * s, angle,
                          driven ? "<DRIVER ID=\"On\" Type=\"Fixed\" TargetID=\"Flexor\" Value=\"0.5\"/>\n" : "");
            auto sim = load(model(text, globalElement("", "0 0 0")));
            QVERIFY(sim);
            sim->step();
            const TorqueReporter *t = nullptr;
            for (const auto &r : sim->reporters())
                if (r->id() == "Moment")
                    t = static_cast<const TorqueReporter *>(r.get());
            QVERIFY(t);
            // Hand-worked: insertion I = (0.1 c, 0, 1 + 0.1 s), origin O = (0, 0, 1.3).
            const Eigen::Vector3d O(0, 0, 1.3), I(0.1 * c, 0, 1 + 0.1 * s), pivot(0, 0, 1);
            const Eigen::Vector3d u = (O - I).normalized();
            const Eigen::Vector3d foot = I + u * (pivot - I).dot(u);
            const double distance = (pivot - foot).norm();
            const Eigen::Vector3d arm = t->worldMomentArm();
            QVERIFY2(std::abs(std::abs(arm.y()) - distance) < 1e-9,
                     qPrintable(QString("%1 vs %2").arg(arm.y()).arg(distance)));
            QVERIFY(std::abs(arm.x()) < 1e-12 && std::abs(arm.z()) < 1e-12);
            // The axis-frame moment arm's first component is the one about the hinge.
            QVERIFY(std::abs(std::abs((t->axisFrame().transpose() * arm).x()) - distance) < 1e-9);
            // With force, the dumped torque is the tension times the moment arm.
            const double tension = sim->muscles()[0]->tension();
            QCOMPARE(tension > 0, driven);
            std::string row;
            t->dumpRow(row, sim->time());
            const QStringList columns = QString::fromStdString(row).split('\t');
            QVERIFY(std::abs(columns[1].toDouble() - tension) < 1e-12);
            for (int k = 0; k < 3; ++k)
                QVERIFY(std::abs(columns[2 + k].toDouble() - tension * arm[k]) <= 1e-12 * (1 + tension));
        }
    }

    void swingClearanceAbortFiresOnlyLowAndFast()
    {
        auto scenario = [](const std::string &velocity) {
            const std::string body = "<BODY ID=\"Ball\" Mass=\"1\" MOI=\"0.1 0.1 0.1 0 0 0\" "
                                     "Position=\"0 0 0.05\" Quaternion=\"1 0 0 0\" LinearVelocity=\"" +
                                     velocity + "\" AngularVelocity=\"0 0 0\"/>\n";
            return model(body + R"(<REPORTER ID="Toe" Type="SwingClearanceAbort" BodyID="Ball" Position="Ball 0 0 -0.02" HeightThreshold="0.04"
 VelocityThreshold="1" DirectionAxis="World 1 0 0"/>
)",
                         globalElement("", "0 0 0"));
        };
        auto fast = load(scenario("2 0 0"));
        QVERIFY(fast);
        runToEnd(*fast, 100);
        QCOMPARE(fast->endReason(), std::string("Failed due to Reporter Abort in: Toe"));
        QCOMPARE(fast->stepCount(), 1LL);
        auto slow = load(scenario("0.5 0 0"));
        runToEnd(*slow, 100);
        QCOMPARE(slow->stepCount(), 100LL);
        auto backwards = load(scenario("-2 0 0"));
        runToEnd(*backwards, 100);
        QCOMPARE(backwards->stepCount(), 100LL);
        // High and fast: no abort either.
        auto high = load(model(R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 0.5" Quaternion="1 0 0 0"
 LinearVelocity="2 0 0" AngularVelocity="0 0 0"/>
<REPORTER ID="Toe" Type="SwingClearanceAbort" BodyID="Ball" Position="Ball 0 0 -0.02" HeightThreshold="0.04"
 VelocityThreshold="1"/>
)",
                               globalElement("", "0 0 0")));
        runToEnd(*high, 100);
        QCOMPARE(high->stepCount(), 100LL);
    }

    void pidTargetMatchDrivesTheTargetError()
    {
        // A forearm on a hinge hangs under gravity; a flexor controlled by PIDTargetMatch should
        // lift it to the target angle of 0.3 rad. With zero gain it stays hanging.
        auto scenario = [](double gain) {
            char text[4096];
            std::snprintf(text, sizeof text, R"(<BODY ID="Ball" Mass="5" MOI="0.05 0.05 0.05 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Weld" Type="Fixed" Body1ID="Ball" Body2ID="World"/>
<BODY ID="Arm" Mass="1" MOI="0.001 0.01 0.01 0 0 0" Position="0.15 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Elbow" Type="Hinge" Body1ID="Arm" Body2ID="Ball" HingeAnchor="World 0 0 1" HingeAxis="World 0 -1 0"
 ParamLoStop="-1" ParamHiStop="1"/>
<MUSCLE ID="Flexor" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Ball" Origin="Ball 0 0 0.3"
 InsertionBodyID="Arm" Insertion="Arm -0.05 0 0" PCA="0.001" FibreLength="0.2" ForcePerUnitArea="300000"
 VMaxFactor="8" ActivationK="0.17"/>
<DATATARGET ID="Lift" Type="Scalar" TargetID="Elbow" DataType="Angle" TargetTimes="0 10" TargetValues="0.3 0.3"/>
<CONTROLLER ID="Pid" Type="PIDTargetMatch" MuscleID="Flexor" DataTargetID="Lift" Kp="2" Ki="0.5" Kd="0.05"/>
<DRIVER ID="Gain" Type="Fixed" TargetID="Pid" Value="%.17g"/>
)",
                          gain);
            return model(text, globalElement());
        };
        auto sim = load(scenario(0.01));
        QVERIFY(sim);
        const DataTarget &target = *sim->dataTargets()[0];
        run(*sim, 20000); // 2 s
        QVERIFY2(std::abs(target.interpolatedError(sim->time())) < 0.05,
                 qPrintable(QString::number(target.interpolatedError(sim->time()))));
        auto off = load(scenario(0));
        run(*off, 20000);
        QVERIFY(std::abs(off->dataTargets()[0]->interpolatedError(off->time())) > 0.3);
    }

    void pidTargetMatchErrorIsAgainstValueNumberIntT()
    {
        // A body welded at z = 1; a Scalar ZP target at 0, 0.5, 1 and 1.5 s of 0.2 … 0.8 m, so
        // error = 1 − target. GaitSym 2014 takes value number (int)t: 0.2 for t in [0, 1),
        // 0.4 for [1, 2), 0.8 for [3, 4), and 0 past the list's end (t >= 4), with one message.
        // pid-target-interpolated interpolates (held at the ends): at 0.7 s 0.48, at 1.2 s 0.68.
        const std::string elements = R"(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0"
 Position="0 0 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Weld" Type="Fixed" Body1ID="Ball" Body2ID="World"/>
<BODY ID="Arm" Mass="1" MOI="0.001 0.01 0.01 0 0 0" Position="0.15 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<MUSCLE ID="Flexor" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Ball"
 Origin="Ball 0 0 0.3" InsertionBodyID="Arm" Insertion="Arm -0.05 0 0" PCA="0.001"
 FibreLength="0.2" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
<DATATARGET ID="Height" Type="Scalar" TargetID="Ball" DataType="ZP" TargetTimes="0 0.5 1 1.5"
 TargetValues="0.2 0.4 0.6 0.8"/>
<CONTROLLER ID="Pid" Type="PIDTargetMatch" MuscleID="Flexor" DataTargetID="Height" Kp="1"
 Ki="0" Kd="0"/>
)";
        auto gaitsym2014 = load(model(elements, globalElement()));
        auto corrected =
            load(model(elements, globalElement("Corrections=\"pid-target-interpolated\"")));
        QVERIFY(gaitsym2014 && corrected);
        const auto &a = *gaitsym2014->targetControllers()[0];
        const auto &b = *corrected->targetControllers()[0];
        const std::pair<double, double> byValueNumber[] = {
            {0, 0.8}, {0.7, 0.8}, {0.99, 0.8}, {1.0, 0.6}, {1.2, 0.6}, {2.5, 0.4}, {3.9, 0.2}};
        for (const auto &[t, error] : byValueNumber)
            QVERIFY2(std::abs(a.error(t) - error) < 1e-15,
                     qPrintable(QString("t %1: %2, expected %3").arg(t).arg(a.error(t)).arg(error)));
        QVERIFY(gaitsym2014->runMessages().empty());
        QCOMPARE(a.error(4.0), 0.0);
        QCOMPARE(a.error(7.5), 0.0);
        QCOMPARE(gaitsym2014->runMessages().size(), size_t(1));
        QVERIFY2(gaitsym2014->runMessages()[0].find("no value number 4") != std::string::npos,
                 gaitsym2014->runMessages()[0].c_str());
        const std::pair<double, double> interpolated[] = {
            {0, 0.8}, {0.7, 0.52}, {1.2, 0.32}, {2.5, 0.2}, {4.0, 0.2}};
        for (const auto &[t, error] : interpolated)
            QVERIFY2(std::abs(b.error(t) - error) < 1e-12,
                     qPrintable(QString("t %1: %2, expected %3").arg(t).arg(b.error(t)).arg(error)));
        QVERIFY(corrected->runMessages().empty());
    }

    void kinematicsRoundTripReplaysThePoses()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("kinematics.tsv").toStdString();
        const std::string text = model(R"(<BODY ID="Ball" Mass="1" MOI="0.01 0.012 0.004 0.001 0 0" Position="0.2 0.1 0.8" Quaternion="20d 1 1 0"
 LinearVelocity="0 1 0" AngularVelocity="1 -2 3"/>
<JOINT ID="Top" Type="Ball" Body1ID="Ball" Body2ID="World" BallAnchor="World 0 0 1"/>
<BODY ID="Alpha" Mass="0.5" MOI="0.005 0.006 0.002 0 0 0" Position="0.4 0.2 0.6" Quaternion="1 0 0 0"
 LinearVelocity="0 -1 0" AngularVelocity="0 0 0"/>
<JOINT ID="Middle" Type="Ball" Body1ID="Alpha" Body2ID="Ball" BallAnchor="World 0.3 0.15 0.7"/>
)");
        SimulationOptions record;
        record.kinematicsOutput = path;
        std::vector<std::vector<Eigen::Vector3d>> original;
        {
            auto sim = load(text, record);
            QVERIFY(sim);
            for (int i = 0; i < 2000; ++i) {
                std::vector<Eigen::Vector3d> poses;
                for (const auto &b : sim->bodies())
                    poses.push_back(b->position());
                original.push_back(poses);
                sim->step();
            }
        }
        DiagnosticList problems;
        auto replayed =
            std::make_shared<KinematicsRecord>(readKinematicsFile(path, {"Alpha", "Ball"}, problems));
        QVERIFY2(!problems.hasErrors(), problems.formatAll().c_str());
        QCOMPARE(replayed->frames.size(), size_t(2000));
        SimulationOptions replay;
        replay.kinematicsInput = replayed;
        auto sim = load(text, replay);
        for (size_t i = 0; i < 2000; ++i) {
            sim->step();
            for (size_t b = 0; b < 2; ++b)
                QVERIFY((sim->bodies()[b]->position() - original[i][b]).norm() < 1e-12);
        }
        QVERIFY(sim->shouldQuit());
        QCOMPARE(sim->endReason(), std::string("end of the kinematics file"));
    }

    void badKinematicsFilesAreLocated()
    {
        QTemporaryDir dir;
        auto write = [&](const char *name, const std::string &content) {
            QFile f(dir.filePath(name));
            if (!f.open(QIODevice::WriteOnly))
                qFatal("cannot write");
            f.write(content.c_str());
            return dir.filePath(name).toStdString();
        };
        std::string header = "time\tBall_X\tBall_Y\tBall_Z\tBall_Q0\tBall_Q1\tBall_Q2\tBall_Q3\t\n";
        DiagnosticList a;
        readKinematicsFile(write("short.tsv", header + "0\t1\t2\t3\t1\t0\t0\n"), {"Ball"}, a);
        QVERIFY2(a.formatAll().find("short.tsv:2:1: error: expected 8 numbers, found 7") !=
                     std::string::npos,
                 a.formatAll().c_str());
        DiagnosticList b;
        readKinematicsFile(write("text.tsv", header + "0\t1\t2\tthree\t1\t0\t0\t0\n"), {"Ball"}, b);
        QVERIFY2(b.formatAll().find("text.tsv:2:7: error: expected a finite number, found \"three\"") !=
                     std::string::npos,
                 b.formatAll().c_str());
        DiagnosticList c;
        readKinematicsFile(write("other.tsv", header), {"Bob"}, c);
        QVERIFY(c.formatAll().find("expected \"Bob_X\"") != std::string::npos);
    }

    void badDataTargetsAreLocated()
    {
        const auto unordered = parse(fallingBody(R"(<DATATARGET ID="T" TargetID="Ball" DataType="ZP" TargetTimes="0.2 0.1" TargetValues="1 2"/>
)"));
        QVERIFY(contains(unordered, "test.xml:7:50: error: DATATARGET \"T\" attribute TargetTimes: target times must increase"));
        const auto count = parse(fallingBody(R"(<DATATARGET ID="T" Type="Vector" TargetID="Ball" TargetTimes="0.1 0.2" TargetValues="1 2 3 4 5"/>
)"));
        QVERIFY(contains(count, "expected 6 values (3 for each of the 2 TargetTimes), found 5"));
        const auto missing = parse(fallingBody(R"(<DATATARGET ID="T" TargetID="Nobody" DataType="ZP" TargetTimes="0.1" TargetValues="1"/>
)"));
        QVERIFY(contains(missing, "no earlier BODY, JOINT, GEOM or REPORTER has the ID \"Nobody\""));
    }
};

GAITSYM_REGISTER_TEST(TestMeasuring)
#include "tst_measuring.moc"
