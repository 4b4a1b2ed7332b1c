// SPDX-License-Identifier: GPL-3.0-or-later
// Drivers and the PIDMuscleLength controller: every driver type sampled against hand-worked
// values, and the controller holding a loaded forearm's muscle at its target length.
#include "TestModels.h"
#include "TestRegistry.h"

#include "model/controllers/PIDMuscleLengthController.h"
#include "model/drivers/Driver.h"
#include "model/muscles/Muscle.h"

#include <algorithm>
#include <array>
#include <cmath>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

// The sample times: 0.011 + 0.037 k for k = 0 … 19, none on a phase or step boundary.
double sampleTime(int k)
{
    return 0.011 + 0.037 * k;
}
using Samples = std::array<double, 20>;

// A base welded to the world and a forearm on a hinge about Y at (0, 0, 1), with a flexor from
// 0.25 m above the elbow to 0.05 m along the forearm.
std::string forearm(const std::string &extra)
{
    return R"(
<BODY ID="Base" Mass="5" MOI="0.05 0.05 0.05 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="Forearm" Mass="1" MOI="0.0004 0.0075 0.0075 0 0 0" Position="0.15 0 1"
 Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT Type="Fixed" ID="BaseWeld" Body1ID="Base" Body2ID="World"/>
<JOINT Type="Hinge" ID="Elbow" Body1ID="Forearm" Body2ID="Base" HingeAnchor="World 0 0 1"
 HingeAxis="World 0 1 0" StartAngleReference="0" ParamLoStop="-70d" ParamHiStop="80d"/>
<MUSCLE ID="Flexor" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base 0 0 0.25" InsertionBodyID="Forearm" Insertion="Forearm -0.1 0 0" PCA="0.0004"
 FibreLength="0.25" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
)" + extra;
}

// Loads the forearm model with extra elements, in gravity, the forearm as the fitness body.
// The forearm with the extra elements, under GLOBAL Corrections (none: GaitSym 2014's numbers).
std::unique_ptr<Simulation> loadForearm(const std::string &extra,
                                        const std::string &corrections = "none")
{
    std::string global = globalElement("Corrections=\"" + corrections + "\"");
    global.replace(global.find("\"Ball\""), 6, "\"Forearm\"");
    return load(model(forearm(extra), global));
}

const Driver &driverOf(const Simulation &sim, const std::string &id)
{
    for (const auto &d : sim.drivers())
        if (d->id() == id)
            return *d;
    qFatal("no driver %s", id.c_str());
}

// The controller run: the muscle's length relative to its target over time.
struct ControllerRun {
    double worstAfterSettling = 0;      // the largest |L / L_target − 1| after the settling time
    double meanAfterSettling = 0;       // its mean
    double signedMeanAfterSettling = 0; // the mean of L / L_target − 1 itself
    double finalError = 0;
    double finalActivation = 0;
    bool loaded = false;
};

// The controller holding the flexor at 0.96 × NominalLength (0.24 m), restarting from the current
// error (pid-restart, as docs/compatibility.md's table was measured). With loadRate > 0 an
// antagonist under the elbow ("Load") pulls the forearm down harder and harder: its activation
// rises linearly from 0 at loadRate per second, so the flexor's activation has to keep rising.
ControllerRun runController(double kp, double ki, double kd, double settle, double duration,
                            double loadRate = 0)
{
    const double nominal = 0.25, target = 0.96; // a target length of 0.24 m
    std::string extra = R"xml(
<CONTROLLER ID="Hold" Type="PIDMuscleLength" MuscleID="Flexor" NominalLength="0.25" Kp=")xml" +
                        QString::number(kp, 'g', 17).toStdString() + R"xml(" Ki=")xml" +
                        QString::number(ki, 'g', 17).toStdString() + R"xml(" Kd=")xml" +
                        QString::number(kd, 'g', 17).toStdString() + R"xml("/>
<DRIVER ID="Target" Type="Fixed" Target="Hold" Value="0.96"/>
)xml";
    if (loadRate > 0)
        extra += R"xml(
<MUSCLE ID="Load" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base 0 0 -0.25" InsertionBodyID="Forearm" Insertion="Forearm -0.1 0 0" PCA="0.0004"
 FibreLength="0.25" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
<DRIVER ID="LoadRamp" Type="Step" Target="Load" LinearInterpolation="true"
 DurationValuePairs="0 0 100 )xml" +
                 QString::number(100 * loadRate, 'g', 17).toStdString() + R"xml("/>
)xml";
    auto sim = loadForearm(extra, "pid-restart");
    ControllerRun result;
    if (!sim)
        return result;
    result.loaded = true;
    const Strap &strap = sim->muscles()[0]->strap();
    const long long steps = llround(duration / 1e-4), settleSteps = llround(settle / 1e-4);
    double sum = 0, signedSum = 0;
    long long counted = 0;
    for (long long n = 0; n < steps; ++n) {
        sim->step();
        const double error = strap.length() / (nominal * target) - 1;
        if (n >= settleSteps) {
            result.worstAfterSettling = std::max(result.worstAfterSettling, std::abs(error));
            sum += std::abs(error);
            signedSum += error;
            ++counted;
        }
        result.finalError = error;
    }
    result.meanAfterSettling = counted ? sum / counted : 0;
    result.signedMeanAfterSettling = counted ? signedSum / counted : 0;
    result.finalActivation = sim->controllers()[0]->activation();
    return result;
}

} // namespace

class TestDrivers : public QObject {
    Q_OBJECT

private slots:
    void everyDriverTypeMatchesHandWorkedValues()
    {
        auto sim = loadForearm(R"(
<DRIVER ID="CyclicStep" Type="Cyclic" Target="Flexor" DurationValuePairs="0.1 1 0.2 2 0.3 3"
 PhaseDelay="0.25"/>
<DRIVER ID="CyclicLinear" Type="Cyclic" Target="Flexor" DurationValuePairs="0.1 1 0.2 2 0.3 3"
 PhaseDelay="0.25" LinearInterpolation="true"/>
<DRIVER ID="CyclicClipped" Type="Cyclic" Target="Flexor" DurationValuePairs="0.1 1 0.2 2 0.3 3"
 PhaseDelay="0.25" LinearInterpolation="true" DriverRange="1.5 2.5"/>
<DRIVER ID="Step" Type="Step" Target="Flexor" DurationValuePairs="0.1 1 0.25 3 0.4 -1"/>
<DRIVER ID="StepLinear" Type="Step" Target="Flexor" DurationValuePairs="0.1 1 0.25 3 0.4 -1"
 LinearInterpolation="true"/>
<DRIVER ID="StepClipped" Type="Step" Target="Flexor" DurationValuePairs="0.1 1 0.25 3 0.4 -1"
 LinearInterpolation="true" DriverRange="0 2"/>
<DRIVER ID="BoxCar" Type="BoxCar" Target="Flexor" CycleTime="0.5" Delay="0.3" Width="0.2"
 Height="2"/>
<DRIVER ID="BoxCarWrapping" Type="BoxCar" Target="Flexor" CycleTime="0.5" Delay="0.8" Width="0.4"
 Height="1.5"/>
<DRIVER ID="Stacked" Type="StackedBoxCar" Target="Flexor" StackSize="2" CycleTimes="0.5 0.3"
 Delays="0.1 0.5" Widths="0.4 0.3" Heights="1 0.8" DriverRange="0 1.5"/>
<DRIVER ID="Fixed" Type="Fixed" Target="Flexor" Value="1.7" DriverRange="0 1"/>
)");
        QVERIFY(sim);
        // Cyclic: the cycle is 0.1 + 0.2 + 0.3 = 0.6 s and t' = (t + 0.6 × 0.75) mod 0.6, so
        // t = 0.011 reads t' = 0.461, in the third interval [0.3, 0.6); the cycle wraps at
        // t = 0.15. Interpolated, the third interval ramps from 3 back to the first value 1:
        // 3 − 2 × 0.161 / 0.3 = 1.926667.
        // clang-format off
        const Samples cyclicStep = {3, 3, 3, 3, 1, 1, 1, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3};
        const Samples cyclicLinear = {1.926666666666667, 1.68, 1.433333333333333,
            1.186666666666667, 1.09, 1.46, 1.83, 2.1, 2.285, 2.47, 2.655, 2.84, 2.966666666666667,
            2.72, 2.473333333333333, 2.226666666666667, 1.98, 1.733333333333333, 1.486666666666667,
            1.24};
        Samples cyclicClipped;
        for (size_t k = 0; k < 20; ++k)
            cyclicClipped[k] = std::clamp(cyclicLinear[k], 1.5, 2.5);
        // Step: absolute times 0.1, 0.25, 0.4; the first value before 0.1, the last held after
        // 0.4. Interpolated: 1 → 3 over [0.1, 0.25], 3 → −1 over [0.25, 0.4].
        const Samples step = {1, 1, 1, 1, 1, 1, 1, 3, 3, 3, 3, -1, -1, -1, -1, -1, -1, -1, -1, -1};
        const Samples stepLinear = {1, 1, 1, 1.293333333333333, 1.786666666666667, 2.28,
            2.773333333333333, 2.466666666666667, 1.48, 0.493333333333333, -0.493333333333333, -1,
            -1, -1, -1, -1, -1, -1, -1, -1};
        Samples stepClipped;
        for (size_t k = 0; k < 20; ++k)
            stepClipped[k] = std::clamp(stepLinear[k], 0.0, 2.0);
        // BoxCar: high while the phase t / 0.5 mod 1 is in (0.3, 0.5), i.e. t in (0.15, 0.25)
        // and (0.65, 0.75); wrapping, in (0.8, 1) or [0, 0.2): t < 0.1, (0.4, 0.6), > 0.65.
        const Samples boxCar = {0, 0, 0, 0, 2, 2, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 2};
        const Samples boxCarWrapping = {1.5, 1.5, 1.5, 0, 0, 0, 0, 0, 0, 0, 0, 1.5, 1.5, 1.5, 1.5,
            1.5, 0, 0, 0, 0};
        // StackedBoxCar: 1 for t in (0.05, 0.25) + (0.55, 0.75), plus 0.8 for the phase t / 0.3
        // mod 1 in (0.5, 0.8): t in (0.15, 0.24) + (0.45, 0.54); 1.8 where they overlap,
        // clipped to 1.5.
        const Samples stacked = {0, 0, 1, 1, 1.5, 1.5, 1.5, 0, 0, 0, 0, 0, 0.8, 0.8, 0.8, 1, 1, 1,
            1, 1};
        // clang-format on
        Samples fixed;
        fixed.fill(1.7); // not clipped: DriverRange has no effect on a Fixed driver

        const std::pair<const char *, const Samples *> expected[] = {
            {"CyclicStep", &cyclicStep},
            {"CyclicLinear", &cyclicLinear},
            {"CyclicClipped", &cyclicClipped},
            {"Step", &step},
            {"StepLinear", &stepLinear},
            {"StepClipped", &stepClipped},
            {"BoxCar", &boxCar},
            {"BoxCarWrapping", &boxCarWrapping},
            {"Stacked", &stacked},
            {"Fixed", &fixed}};
        for (const auto &[id, values] : expected) {
            const Driver &d = driverOf(*sim, id);
            for (int k = 0; k < 20; ++k) {
                const double t = sampleTime(k);
                const double v = d.value(t);
                QVERIFY2(std::abs(v - (*values)[size_t(k)]) < 1e-12,
                         qPrintable(QString("%1 at t = %2: %3, expected %4")
                                        .arg(id)
                                        .arg(t)
                                        .arg(v, 0, 'g', 17)
                                        .arg((*values)[size_t(k)], 0, 'g', 17)));
            }
        }
        // The cycle time comes from the last cycling driver in the file.
        QCOMPARE(sim->cycleTime(), 0.5);
    }

    void cyclicDriverRepeatsEveryCycle()
    {
        auto sim = loadForearm(R"(
<DRIVER ID="D" Type="Cyclic" Target="Flexor" DurationValuePairs="0.1 1 0.2 2 0.3 3"
 PhaseDelay="0.4" LinearInterpolation="true"/>
)");
        QVERIFY(sim);
        const Driver &d = driverOf(*sim, "D");
        QCOMPARE(sim->cycleTime(), 0.6);
        for (int k = 0; k < 20; ++k) {
            const double t = sampleTime(k);
            QVERIFY(std::abs(d.value(t) - d.value(t + 0.6)) < 1e-12);
            QVERIFY(std::abs(d.value(t) - d.value(t + 6.0)) < 1e-9);
        }
        // PhaseDelay 0.4: t = 0 reads t' = 0.6 × 0.6 = 0.36, 0.06 into the last interval:
        // 3 − 2 × 0.06 / 0.3 = 2.6.
        QVERIFY(std::abs(d.value(0) - 2.6) < 1e-12);
    }

    void pidMuscleLengthControllerFollowsTheGaitSym2014Rule_data()
    {
        QTest::addColumn<QString>("corrections");
        QTest::newRow("gaitsym2014") << "none";
        QTest::newRow("pid-restart") << "pid-restart";
    }

    void pidMuscleLengthControllerFollowsTheGaitSym2014Rule()
    {
        // Replayed step by step from the strap length the controller sees (that of the previous
        // step): e = setpoint − L / NominalLength, I += e h, D = (e − e_prev) / h, activation =
        // clamp(previous − (Kp e + Ki I + Kd D), 0, 1); I and e_prev restart at the first step
        // and when the setpoint changes (here at t = 0.2 s, from a Step driver): e_prev to 0 as
        // in GaitSym 2014, or to e with the pid-restart correction.
        QFETCH(QString, corrections);
        const bool fromCurrentError = corrections == "pid-restart";
        const double kp = 0.002, ki = 0.01, kd = 0.001, nominal = 0.25, h = 1e-4;
        auto sim = loadForearm(R"(
<CONTROLLER ID="Hold" Type="PIDMuscleLength" MuscleID="Flexor" NominalLength="0.25" Kp="0.002"
 Ki="0.01" Kd="0.001"/>
<DRIVER ID="Target" Type="Step" Target="Hold" DurationValuePairs="0 0.96 0.2 0.98"/>
)",
                               corrections.toStdString());
        QVERIFY(sim);
        const Driver &driver = driverOf(*sim, "Target");
        const auto &controller = *sim->controllers()[0];
        const Muscle &muscle = *sim->muscles()[0];
        double setpoint = 0, integral = 0, previousError = 0, activation = 0, worst = 0;
        int resets = 0;
        for (int n = 0; n < 4000; ++n) {
            const double sp = driver.value(sim->time());
            const double error = sp - muscle.strap().length() / nominal;
            if (n == 0 || sp != setpoint) {
                setpoint = sp;
                integral = 0;
                previousError = fromCurrentError ? error : 0.0;
                ++resets;
            }
            integral += error * h;
            const double derivative = (error - previousError) / h;
            previousError = error;
            activation =
                std::clamp(activation - (kp * error + ki * integral + kd * derivative), 0.0, 1.0);
            sim->step();
            worst = std::max(worst, std::abs(controller.activation() - activation));
        }
        QCOMPARE(resets, 2);
        QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
        QVERIFY(std::abs(muscle.activation() - activation) < 1e-12);
    }

    void pidRestartKicksByKdErrorOverTheStep()
    {
        // Only Kd. On the step the setpoint changes (at t = 0.05 s, from 1.02 to 1.0), GaitSym
        // 2014 restarts from a previous error of 0, so the derivative term is e/h and the
        // activation moves by −Kd·e/h; pid-restart restarts from the current error, D = 0, and
        // the activation does not move. Here e ≈ −0.02 (the muscle 2% long), so GaitSym 2014's
        // kick raises the activation by about 0.2·Kd/h, and nothing clamps it.
        const double kd = 1e-5, nominal = 0.25, h = 1e-4;
        const char *elements = R"(
<CONTROLLER ID="Hold" Type="PIDMuscleLength" MuscleID="Flexor" NominalLength="0.25" Kp="0"
 Ki="0" Kd="1e-5"/>
<DRIVER ID="Target" Type="Step" Target="Hold" DurationValuePairs="0 1.02 0.05 1.0"/>
)";
        // The change of activation on the restart step, and Kd·e/h for that step's error.
        struct Kick {
            double change = 1e300, kdErrorOverH = 0;
        };
        auto kickAtTheChange = [&](const std::string &corrections) {
            Kick kick;
            auto sim = loadForearm(elements, corrections);
            if (!sim)
                return kick;
            const Driver &driver = driverOf(*sim, "Target");
            const auto &controller = *sim->controllers()[0];
            const Strap &strap = sim->muscles()[0]->strap();
            double setpoint = driver.value(0);
            for (int n = 0; n < 1000; ++n) {
                const double sp = driver.value(sim->time());
                const double error = sp - strap.length() / nominal;
                const double before = controller.activation();
                sim->step();
                if (n > 0 && sp != setpoint) {
                    kick.change = controller.activation() - before;
                    kick.kdErrorOverH = kd * error / h;
                    return kick;
                }
                setpoint = sp;
            }
            return kick;
        };
        const Kick gaitsym2014 = kickAtTheChange("none");
        const Kick corrected = kickAtTheChange("pid-restart");
        QVERIFY2(gaitsym2014.kdErrorOverH < -1e-3,
                 qPrintable(QString::number(gaitsym2014.kdErrorOverH)));
        QVERIFY2(std::abs(gaitsym2014.change + gaitsym2014.kdErrorOverH) <
                     1e-12 * std::abs(gaitsym2014.kdErrorOverH),
                 qPrintable(QString("%1 %2").arg(gaitsym2014.change, 0, 'g', 17)
                                .arg(-gaitsym2014.kdErrorOverH, 0, 'g', 17)));
        QCOMPARE(corrected.change, 0.0);
    }

    void pidMuscleLengthControllerHoldsTheTargetLength()
    {
        // The forearm hangs under gravity from the flexor (length 0.255 m at the start); the
        // controller's Fixed driver asks for 0.96 × NominalLength 0.25 = 0.24 m.
        const ControllerRun run = runController(0.002, 0, 0.001, 1.0, 3.0);
        QVERIFY(run.loaded);
        QVERIFY2(run.worstAfterSettling < 0.02,
                 qPrintable(QString::number(run.worstAfterSettling)));
        QVERIFY2(std::abs(run.finalError) < 0.002, qPrintable(QString::number(run.finalError)));
        // It holds the forearm up: the activation balances gravity, neither 0 nor saturated.
        QVERIFY(run.finalActivation > 0.1 && run.finalActivation < 0.5);
    }

    void pidSteadyStateErrorNeedsTheIntegratingTerm()
    {
        // Because each step subtracts the PID output from the previous activation, the terms act
        // on the activation one order up: Kd e (per step) sums to a proportional term, Kp e to
        // an integral and Ki ∫e to a double integral. With Kd alone the forearm settles with a
        // steady offset (gravity needs activation, which needs error); adding the term that
        // integrates (Kp here) removes it. Ki, a double integral on this loop, destabilises it
        // already at small values, so it cannot be what removes the offset.
        const ControllerRun proportional = runController(0, 0, 0.001, 1.0, 3.0);
        const ControllerRun integrating = runController(0.002, 0, 0.001, 1.0, 3.0);
        QVERIFY(proportional.loaded && integrating.loaded);
        // Settled: the offset does not change over the last 2 s.
        QVERIFY(proportional.worstAfterSettling - proportional.meanAfterSettling < 1e-3);
        QVERIFY2(proportional.finalError > 0.05,
                 qPrintable(QString::number(proportional.finalError)));
        QVERIFY(std::abs(integrating.finalError) < 0.02 * proportional.finalError);
        QVERIFY(integrating.meanAfterSettling < 0.1 * proportional.meanAfterSettling);
    }

    void pidIntegralGainRemovesTheLagBehindASteadilyGrowingLoad()
    {
        // Under GaitSym 2014's law (activation = previous − output) the terms act one order up
        // on the activation: Kd e is a proportional term (gain Kd / h), Kp e an integral one
        // (Kp / h) and Ki ∫e a double integral (Ki / h). Against a load that grows steadily the
        // activation has to rise at a constant rate r, and with Ki = 0 that leaves a constant lag
        // e = r h / Kp (here r ≈ 0.045 /s: 0.045 × 1e-4 / 0.002 / 0.96 = 2.3e-3). Raising Ki
        // from 0 removes it, up to where the loop starts to ring (Ki = 0.01 is worse again).
        const double kp = 0.002, kd = 0.001, rate = 0.05;
        const ControllerRun lag = runController(kp, 0, kd, 7.0, 10.0, rate);
        const ControllerRun someKi = runController(kp, 0.001, kd, 7.0, 10.0, rate);
        const ControllerRun moreKi = runController(kp, 0.002, kd, 7.0, 10.0, rate);
        QVERIFY(lag.loaded && someKi.loaded && moreKi.loaded);
        // Ki = 0: a steady lag (the muscle a little long), the same over the last 3 s.
        QVERIFY2(lag.signedMeanAfterSettling > 1.5e-3 && lag.signedMeanAfterSettling < 3.5e-3,
                 qPrintable(QString::number(lag.signedMeanAfterSettling)));
        QVERIFY(lag.worstAfterSettling - lag.meanAfterSettling < 1e-4);
        // Raising Ki lowers the error over the same window.
        QVERIFY2(someKi.meanAfterSettling < 0.25 * lag.meanAfterSettling,
                 qPrintable(QString::number(someKi.meanAfterSettling)));
        QVERIFY2(moreKi.meanAfterSettling < 0.01 * lag.meanAfterSettling,
                 qPrintable(QString::number(moreKi.meanAfterSettling)));
        // Each reaches the target within 2% by 2 s and stays there, with the load still rising.
        for (double ki : {0.0, 0.001, 0.002}) {
            const ControllerRun held = runController(kp, ki, kd, 2.0, 10.0, rate);
            QVERIFY2(held.worstAfterSettling < 0.02,
                     qPrintable(QString("Ki %1: %2").arg(ki).arg(held.worstAfterSettling)));
            QVERIFY(held.finalActivation > 0.5 && held.finalActivation < 0.9);
        }
    }

    void pidIntegralGainAddsNothingAgainstAConstantLoad()
    {
        // Against gravity alone Kp (integrating under this law) already takes the error to 0,
        // so there is no steady-state error for Ki to remove: with Ki it only settles later.
        const ControllerRun none = runController(0.002, 0, 0.001, 7.0, 10.0);
        const ControllerRun withKi = runController(0.002, 0.002, 0.001, 7.0, 10.0);
        QVERIFY(none.loaded && withKi.loaded);
        QVERIFY2(none.worstAfterSettling < 1e-6,
                 qPrintable(QString::number(none.worstAfterSettling)));
        QVERIFY2(withKi.worstAfterSettling < 1e-3,
                 qPrintable(QString::number(withKi.worstAfterSettling)));
        QVERIFY(none.meanAfterSettling <= withKi.meanAfterSettling);
    }

    void pidIntegralGainWithoutKpDoesNotSettle()
    {
        // With Kp = 0 the loop has a proportional term (Kd) and a double integral (Ki) but no
        // single integral: its characteristic polynomial lacks a term, so by the Routh-Hurwitz
        // test no Ki > 0 is stable. Kd alone holds a steady offset; adding Ki makes it swing more
        // and more instead of removing the offset.
        const ControllerRun offset = runController(0, 0, 0.001, 7.0, 10.0);
        const ControllerRun middle = runController(0, 1e-4, 0.001, 4.0, 7.0);
        const ControllerRun late = runController(0, 1e-4, 0.001, 7.0, 10.0);
        QVERIFY(offset.loaded && middle.loaded && late.loaded);
        QVERIFY(offset.worstAfterSettling - offset.meanAfterSettling < 1e-4);
        QVERIFY2(late.worstAfterSettling > 0.02,
                 qPrintable(QString::number(late.worstAfterSettling)));
        QVERIFY2(
            late.worstAfterSettling > middle.worstAfterSettling,
            qPrintable(
                QString("%1 then %2").arg(middle.worstAfterSettling).arg(late.worstAfterSettling)));
    }
};

GAITSYM_REGISTER_TEST(TestDrivers)
#include "tst_drivers.moc"
