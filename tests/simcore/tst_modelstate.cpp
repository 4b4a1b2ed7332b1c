// SPDX-License-Identifier: GPL-3.0-or-later
// Model state: a state written part way through a run loads again and continues the run.
#include "TestModels.h"
#include "TestRegistry.h"

#include "model/muscles/Muscle.h"

#include <QTemporaryDir>

#include <algorithm>
#include <cmath>

using namespace gaitsym;
using namespace gaitsym::test;

class TestModelState : public QObject {
    Q_OBJECT

private:
    // A 3D chain: hinge to the world, ball joint, slider and a geom and reporter, moving.
    static std::string chain(const std::string &extraGlobal = "")
    {
        return model(R"(<ENVIRONMENT Plane="0 0 1 0"/>
<BODY ID="Ball" Mass="1.2" MOI="0.016 0.016 0.0006 0 0 0" Quaternion="30d 0 1 0"
 Position="World 0 0 1.2 0 0 0.2" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Shoulder" Type="Hinge" Body1ID="World" Body2ID="Ball" HingeAnchor="World 0 0 1.2"
 HingeAxis="World 0 1 0" ParamLoStop="-1000" ParamHiStop="1000"/>
<BODY ID="Lower" Mass="0.8" MOI="0.0082 0.0082 0.0004 0.0002 0 0" Quaternion="Ball -50d 0 1 0"
 Position="Ball 0 0 -0.2 0 0 0.175" LinearVelocity="0 0.3 0" AngularVelocity="0.5 0 0"/>
<JOINT ID="Elbow" Type="Ball" Body1ID="Ball" Body2ID="Lower" BallAnchor="Ball 0 0 -0.2"/>
<BODY ID="Slide" Mass="0.3" MOI="0.001 0.001 0.001 0 0 0" Quaternion="Lower 1 0 0 0"
 Position="Lower 0.05 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Rail" Type="Slider" Body1ID="Lower" Body2ID="Slide" SliderAxis="Lower 0 0 1"
 ParamLoStop="-0.1" ParamHiStop="0.1"/>
<GEOM ID="Knob" Type="Sphere" BodyID="Slide" Position="Slide 0 0 0" Quaternion="Slide 1 0 0 0" Radius="0.02"/>
<REPORTER ID="Tip" Type="Position" BodyID="Lower" Position="Lower 0 0 -0.175" Quaternion="Lower 1 0 0 0"/>
)",
                     globalElement(extraGlobal));
    }

    static std::vector<Eigen::Vector3d> positions(const Simulation &sim)
    {
        std::vector<Eigen::Vector3d> p;
        for (const auto &b : sim.bodies())
            p.push_back(b->position());
        return p;
    }

    // A forearm on an elbow hinge at (0, 0, 1) below an upper arm that hangs from a shoulder
    // hinge, with one muscle of each type between the two, driven by Cyclic drivers; the MinettiAlexander flexor is held by a
    // PIDMuscleLength controller whose target length is itself cyclic. The Extended muscle's
    // tendon is sized with 1 mm (TendonLength -1), the Complete one has damped elements. (No
    // Fixed joint: ODE's fixed joint keeps the relative pose of its bodies at its creation, which
    // a model-state file does not carry, so a reloaded weld would not hold quite the same pose.)
    // Every muscle type, a PID controller and drivers, with GLOBAL Corrections as given.
    static std::string musclesOnAForearm(const std::string &corrections)
    {
        std::string global = globalElement("Corrections=\"" + corrections + "\"");
        global.replace(global.find("\"Ball\""), 6, "\"Forearm\"");
        return model(R"(
<BODY ID="Base" Mass="2" MOI="0.02 0.02 0.002 0 0 0" Position="World 0 0 1"
 Quaternion="World 1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="Forearm" Mass="1" MOI="0.0004 0.0075 0.0075 0 0 0" Position="World 0.15 0 1"
 Quaternion="World 1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT Type="Hinge" ID="Shoulder" Body1ID="World" Body2ID="Base" HingeAnchor="World 0 0 1.3"
 HingeAxis="World 0 1 0" ParamLoStop="-1000" ParamHiStop="1000"/>
<JOINT Type="Hinge" ID="Elbow" Body1ID="Base" Body2ID="Forearm" HingeAnchor="World 0 0 1"
 HingeAxis="World 0 1 0" StartAngleReference="0" ParamLoStop="-80d" ParamHiStop="80d"/>
<MUSCLE ID="Flexor" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base 0 0 0.25" InsertionBodyID="Forearm" Insertion="Forearm -0.1 0 0" PCA="0.0004"
 FibreLength="0.25" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
<MUSCLE ID="Extended" Type="MinettiAlexanderExtended" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base 0.02 0 0.2" InsertionBodyID="Forearm" Insertion="Forearm -0.08 0 0" PCA="0.0003"
 FibreLength="0.2" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17" TendonLength="-1"
 SerialStrainAtFmax="0.06" ParallelStrainAtFmax="0.6" ActivationKinetics="true"/>
<MUSCLE ID="Complete" Type="MinettiAlexanderComplete" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base -0.02 0 0.22" InsertionBodyID="Forearm" Insertion="Forearm -0.12 0 0" PCA="0.0003"
 FibreLength="0.2" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17" TendonLength="-1"
 SerialStrainAtFmax="0.06" ParallelStrainAtFmax="0.6" Width="0.8" SerialStrainRateAtFmax="1"
 ParallelStrainRateAtFmax="1" SerialStrainModel="Linear" ParallelStrainModel="Square"
 ActivationKinetics="true" FastTwitchProportion="0.5" TActivationA="0.08" TActivationB="-0.0235"
 TDeactivationA="0.09" TDeactivationB="-0.028"/>
<MUSCLE ID="UGM" Type="UmbergerGerritsenMartin" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base 0 0 -0.23" InsertionBodyID="Forearm" Insertion="Forearm -0.1 0 0" PCA="0.0003"
 FibreLength="0.2" TendonLength="0.03" SerialStrainModel="Linear" SerialStrainAtFmax="0.06"
 ParallelStrainModel="Square" ParallelStrainAtFmax="0.6" ForcePerUnitArea="300000"
 VMaxFactor="12" MuscleDensity="1060" FastTwitchProportion="0.5" Width="0.5" Aerobic="false"
 AllowReverseWork="false"/>
<MUSCLE ID="Spring" Type="DampedSpring" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base 0 0 -0.2" InsertionBodyID="Forearm" Insertion="Forearm 0.1 0 0"
 UnloadedLength="0.3" SpringConstant="1000000" Area="0.0001" Damping="10000"/>
<CONTROLLER ID="Hold" Type="PIDMuscleLength" MuscleID="Flexor" NominalLength="0.25" Kp="0.002"
 Ki="0.01" Kd="0.001"/>
<DRIVER ID="HoldTarget" Type="Cyclic" Target="Hold" DurationValuePairs="0.13 0.96 0.21 1.02 0.17 0.99"
 LinearInterpolation="true"/>
<DRIVER ID="ExtendedDrive" Type="Cyclic" Target="Extended" DurationValuePairs="0.11 0.1 0.23 0.7 0.19 0.3"/>
<DRIVER ID="CompleteDrive" Type="Cyclic" Target="Complete"
 DurationValuePairs="0.17 0.05 0.13 0.8 0.21 0.4" LinearInterpolation="true"/>
<DRIVER ID="UGMDrive" Type="Cyclic" Target="UGM" DurationValuePairs="0.19 0.6 0.16 0.05 0.12 0.3"
 PhaseDelay="0.3"/>
<DRIVER ID="SpringDrive" Type="Cyclic" Target="Spring" DurationValuePairs="0.2 1 0.3 0.5"/>
)",
                     global);
    }

    // The muscle tensions and body positions after each step from here on.
    struct Trace {
        std::vector<std::vector<double>> tensions;
        std::vector<std::vector<Eigen::Vector3d>> positions;
    };
    static Trace trace(Simulation &sim, long long steps)
    {
        Trace t;
        for (long long i = 0; i < steps; ++i) {
            sim.step();
            std::vector<double> tensions;
            for (const auto &m : sim.muscles())
                tensions.push_back(m->tension());
            t.tensions.push_back(tensions);
            t.positions.push_back(positions(sim));
        }
        return t;
    }

    // The worst differences of two traces: tensions relative to max(|T|, 1 N) in the first step
    // and over all steps, and positions relative to max(|p|, 1 m).
    struct Differences {
        double firstTension = 0, tension = 0, position = 0;
    };
    static Differences worstDifference(const Trace &a, const Trace &b)
    {
        double tension = 0, position = 0, firstTension = 0;
        for (size_t i = 0; i < a.tensions.size(); ++i) {
            for (size_t k = 0; k < a.tensions[i].size(); ++k)
                tension = std::max(tension, std::abs(a.tensions[i][k] - b.tensions[i][k]) /
                                                std::max(std::abs(a.tensions[i][k]), 1.0));
            for (size_t k = 0; k < a.positions[i].size(); ++k)
                position = std::max(position, (a.positions[i][k] - b.positions[i][k]).norm() /
                                                  std::max(a.positions[i][k].norm(), 1.0));
            if (i == 0)
                firstTension = tension;
        }
        return {firstTension, tension, position};
    }

    // Runs the muscle model to 0.5 s, writes its state in the given form, reloads it with
    // --continue-time and runs on to 1 s; returns the worst differences from the straight run.
    static Differences continueMusclesFromState(ModelStateForm form,
                                                const std::string &corrections)
    {
        auto straight = load(musclesOnAForearm(corrections));
        if (!straight)
            return {1e300, 1e300, 1e300};
        run(*straight, 5000);
        const Trace expected = trace(*straight, 5000);

        QTemporaryDir dir;
        const std::string path = dir.filePath("muscles.xml").toStdString();
        auto first = load(musclesOnAForearm(corrections));
        run(*first, 5000);
        std::string message;
        if (!first->writeModelState(path, form, false, message)) {
            qWarning("%s", message.c_str());
            return {1e300, 1e300, 1e300};
        }
        const ModelDescription state = parseModelFile(path, ParseOptions());
        if (state.diagnostics.hasErrors()) {
            qWarning("%s", state.diagnostics.formatAll().c_str());
            return {1e300, 1e300, 1e300};
        }
        SimulationOptions continueOptions;
        continueOptions.continueTime = true;
        Simulation second(state, continueOptions);
        return worstDifference(expected, trace(second, 5000));
    }

private slots:
    void roundTripContinuesTheRun()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("state.xml").toStdString();
        auto straight = load(chain());
        QVERIFY(straight);
        run(*straight, 10000);

        auto first = load(chain());
        QVERIFY(first);
        run(*first, 5000);
        std::string message;
        QVERIFY2(first->writeModelState(path, ModelStateForm::Relative, false, message),
                 message.c_str());
        const ModelDescription state = parseModelFile(path, ParseOptions());
        QVERIFY2(!state.diagnostics.hasErrors(), state.diagnostics.formatAll().c_str());
        QVERIFY(state.stateSimulationTime);
        QVERIFY(std::abs(*state.stateSimulationTime - 0.5) < 1e-9);

        SimulationOptions continueOptions;
        continueOptions.continueTime = true;
        Simulation second(state, continueOptions);
        QVERIFY(std::abs(second.time() - 0.5) < 1e-9);
        // The reloaded pose is the saved one, except that a body placed by its joint's anchors
        // closes that joint's small position error.
        const auto saved = positions(*first);
        const auto reloaded = positions(second);
        for (size_t i = 0; i < saved.size(); ++i)
            QVERIFY2((saved[i] - reloaded[i]).norm() < 1e-6,
                     qPrintable(QString::number((saved[i] - reloaded[i]).norm())));
        run(second, 5000);
        const auto a = positions(*straight);
        const auto b = positions(second);
        double worst = 0;
        for (size_t i = 0; i < a.size(); ++i)
            worst = std::max(worst, (a[i] - b[i]).norm());
        QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
        // Without --continue-time a state starts at t = 0, as in GaitSym 2014.
        Simulation fresh(state, SimulationOptions());
        QCOMPARE(fresh.time(), 0.0);
    }

    void muscleStatesContinueTheRun_data()
    {
        // GaitSym 2014's computations (the default) and every correction.
        QTest::addColumn<QString>("corrections");
        QTest::newRow("gaitsym2014") << "none";
        QTest::newRow("corrected") << "all";
    }

    void muscleStatesContinueTheRun()
    {
        QFETCH(QString, corrections);
        const std::string set = corrections.toStdString();
        // The model does something worth continuing: every muscle pulls in the second half and
        // the forearm swings.
        auto sim = load(musclesOnAForearm(set));
        QVERIFY(sim);
        run(*sim, 5000);
        const Trace t = trace(*sim, 5000);
        for (size_t k = 0; k < sim->muscles().size(); ++k) {
            double most = 0;
            for (const auto &row : t.tensions)
                most = std::max(most, row[k]);
            QVERIFY2(most > 1, sim->muscles()[k]->id().c_str());
        }
        double lowest = 1e300, highest = -1e300;
        for (const auto &row : t.positions) {
            lowest = std::min(lowest, row[1].z());
            highest = std::max(highest, row[1].z());
        }
        QVERIFY2(highest - lowest > 0.01, qPrintable(QString::number(highest - lowest)));

        // The file carries each type's own state.
        QTemporaryDir dir;
        const std::string path = dir.filePath("muscles.xml").toStdString();
        std::string message;
        QVERIFY2(sim->writeModelState(path, ModelStateForm::World, false, message),
                 message.c_str());
        const ModelDescription state = parseModelFile(path, ParseOptions());
        QVERIFY2(!state.diagnostics.hasErrors(), state.diagnostics.formatAll().c_str());
        for (const auto &m : state.muscles) {
            if (m.type == MuscleType::MinettiAlexander || m.type == MuscleType::DampedSpring)
                continue;
            QVERIFY2(m.tendonLength > 0 && m.initialFibreLength > 0 && m.startActivation,
                     m.id.c_str());
            if (m.type == MuscleType::MinettiAlexanderExtended)
                QVERIFY(m.savedSerialStiffness);
        }

        // World form: the bodies are placed exactly where they were and every muscle's state is
        // restored, so the first step after the reload gives exactly the straight run's
        // tensions and the run goes on as the straight one.
        const Differences world = continueMusclesFromState(ModelStateForm::World, set);
        QVERIFY2(world.firstTension == 0, qPrintable(QString::number(world.firstTension)));
        QVERIFY2(world.position < 1e-6, qPrintable(QString::number(world.position)));
        // The hinges keep the small separation of their anchors that they had when saved
        // (Body2HingeAnchor is read back), so their error correction continues too.
        QVERIFY2(world.tension < 1e-6, qPrintable(QString::number(world.tension)));

        // Relative form: the upper arm and forearm are re-placed by their hinges' anchors, so
        // they start up to the joints' constraint errors (~1e-9 m) from the saved pose; the
        // first step's tensions come from the saved strap lengths and velocities, so they need
        // only agree closely, not exactly; the closed joint errors then change the run slightly.
        const Differences relative = continueMusclesFromState(ModelStateForm::Relative, set);
        qInfo("muscle state continuation: world %.3g %.3g %.3g, relative %.3g %.3g %.3g "
              "(first-step tension, tension, position)",
              world.firstTension, world.tension, world.position, relative.firstTension,
              relative.tension, relative.position);
        // Under GaitSym 2014's PID restart the controller's setpoint (a linearly interpolated
        // Cyclic driver) changes every step and each restart kicks by Kd·e/h, a gain of 10 on
        // the error per step, so those small differences grow about ten times more.
        const double tolerance = set == "none" ? 1e-5 : 1e-6;
        QVERIFY2(relative.firstTension < 1e-9, qPrintable(QString::number(relative.firstTension)));
        QVERIFY2(relative.tension < tolerance, qPrintable(QString::number(relative.tension)));
        QVERIFY2(relative.position < tolerance, qPrintable(QString::number(relative.position)));
    }

    void worldFormRoundTripsToo()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("world.xml").toStdString();
        auto first = load(chain());
        QVERIFY(first);
        run(*first, 3000);
        std::string message;
        QVERIFY(first->writeModelState(path, ModelStateForm::World, false, message));
        const ModelDescription state = parseModelFile(path, ParseOptions());
        QVERIFY2(!state.diagnostics.hasErrors(), state.diagnostics.formatAll().c_str());
        Simulation second(state, SimulationOptions());
        const auto saved = positions(*first);
        const auto reloaded = positions(second);
        for (size_t i = 0; i < saved.size(); ++i)
            QVERIFY((saved[i] - reloaded[i]).norm() < 1e-12);
    }

    void stateIsWrittenBeforeTheStepAndDropsItsTrigger()
    {
        QTemporaryDir dir;
        SimulationOptions options;
        options.outputDirectory = dir.path().toStdString();
        auto sim = load(chain("OutputModelStateAtTime=\"0.25\" OutputModelStateFilename=\"s.xml\" "
                              "AbortAfterModelStateOutput=\"true\""),
                        options);
        QVERIFY(sim);
        runToEnd(*sim, 10000);
        QCOMPARE(sim->endReason(), std::string("Abort because ModelState successfully written"));
        QCOMPARE(sim->modelStateFiles().size(), size_t(1));
        const ModelDescription state = parseModelFile(sim->modelStateFiles()[0], ParseOptions());
        QVERIFY2(!state.diagnostics.hasErrors(), state.diagnostics.formatAll().c_str());
        QVERIFY(!state.global.hasOutputModelStateAtTime);
        QVERIFY(!state.global.abortAfterModelStateOutput);
        // Written before the step at which t first reached 0.25 s.
        QVERIFY(std::abs(*state.stateSimulationTime - 0.25) < 1e-4);
    }
};

GAITSYM_REGISTER_TEST(TestModelState)
#include "tst_modelstate.moc"
