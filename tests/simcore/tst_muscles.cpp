// SPDX-License-Identifier: GPL-3.0-or-later
// The muscle models against numbers worked by hand: isometric force, force-velocity, elastic
// elements, slack tendons, activation kinetics, UGM heat rates and a spring-mass's energy.
#include "TestModels.h"
#include "TestRegistry.h"

#include "model/muscles/DampedSpringMuscle.h"
#include "model/muscles/MinettiAlexanderCompleteMuscle.h"
#include "model/muscles/MinettiAlexanderExtendedMuscle.h"
#include "model/muscles/MinettiAlexanderMuscle.h"
#include "model/muscles/UmbergerGerritsenMartinMuscle.h"

#include <array>
#include <cmath>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

// A strap whose length the test sets (no bodies, so no forces are applied anywhere).
class HeldStrap : public Strap {
public:
    HeldStrap() : Strap("HeldStrap") {}
    double target = 0.35;

protected:
    double computeGeometry() override { return target; }
};

struct Rig {
    std::unique_ptr<Muscle> muscle;
    HeldStrap *strap = nullptr;
    // Moves the strap to a new length over dt (the velocity is the backward difference).
    void moveTo(double length, double dt) {
        strap->target = length;
        muscle->strap().calculate(dt);
    }
    // Holds the strap for n steps of dt at a constant stimulation.
    void hold(double stimulation, double dt, int n) {
        for (int i = 0; i < n; ++i) {
            muscle->setActivation(stimulation, dt);
            muscle->strap().calculate(dt);
        }
    }
};

// The muscle at a held length, computing as GaitSym 2014 did unless corrections are given.
Rig makeRig(const MuscleDescription &d, double length, const CorrectionSet &corrections = {}) {
    auto strap = std::make_unique<HeldStrap>();
    HeldStrap *raw = strap.get();
    raw->target = length;
    Rig rig{createMuscle(d, std::move(strap), corrections), raw};
    rig.muscle->lateInitialise();
    return rig;
}

// F0 = 0.001 m² × 300 kPa = 300 N; VMax = 0.1 m × 10/s = 1 m/s; K = 0.17.
MuscleDescription minettiAlexander(MuscleType type) {
    MuscleDescription d;
    d.type = type;
    d.id = "M";
    d.pca = 0.001;
    d.forcePerUnitArea = 300000;
    d.fibreLength = 0.1;
    d.vMaxFactor = 10;
    d.activationK = 0.17;
    d.tendonLength = -1;
    d.serialStrainAtFmax = 0.06;
    d.parallelStrainAtFmax = 0.1;
    d.width = 1;
    return d;
}

// Fmax = 0.001 m² × 250 kPa = 250 N, lopt 0.1 m, tendon 0.25 m, Width (half width) 0.5.
MuscleDescription umberger() {
    MuscleDescription d;
    d.type = MuscleType::UmbergerGerritsenMartin;
    d.id = "U";
    d.pca = 0.001;
    d.forcePerUnitArea = 250000;
    d.fibreLength = 0.1;
    d.tendonLength = 0.25;
    d.serialStrainAtFmax = 0.04;
    d.parallelStrainAtFmax = 0.3;
    d.vMaxFactor = 12;
    d.muscleDensity = 1059.7;
    d.fastTwitchProportion = 0.4;
    d.width = 0.5;
    d.aerobic = true;
    return d;
}

bool near(double actual, double expected, double relative) {
    return std::abs(actual - expected) <= relative * std::abs(expected);
}

QString numbers(double actual, double expected) {
    return QString("actual %1 expected %2").arg(actual, 0, 'g', 17).arg(expected, 0, 'g', 17);
}

// A mass on a frictionless X slider between two DampedSprings anchored at x = 0 and x = 2
// (unloaded length 0.5 m, so both stay stretched), started 0.1 m off centre, gravity off.
std::string springMass(double springConstant) {
    char text[4096];
    std::snprintf(
        text, sizeof text,
        "<BODY ID=\"Ball\" Mass=\"1\" MOI=\"0.1 0.1 0.1 0 0 0\" Quaternion=\"1 0 0 0\" "
        "Position=\"1.1 0 0\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
        "<JOINT ID=\"Rail\" Type=\"Slider\" Body1ID=\"Ball\" Body2ID=\"World\" "
        "SliderAxis=\"World 1 0 0\"/>\n"
        "<MUSCLE ID=\"Left\" Type=\"DampedSpring\" Strap=\"TwoPoint\" OriginBodyID=\"World\" "
        "Origin=\"0 0 0\" InsertionBodyID=\"Ball\" Insertion=\"1.1 0 0\" UnloadedLength=\"0.5\" "
        "SpringConstant=\"%.17g\" Area=\"1e-4\" Damping=\"0\"/>\n"
        "<MUSCLE ID=\"Right\" Type=\"DampedSpring\" Strap=\"TwoPoint\" OriginBodyID=\"World\" "
        "Origin=\"2 0 0\" InsertionBodyID=\"Ball\" Insertion=\"1.1 0 0\" UnloadedLength=\"0.5\" "
        "SpringConstant=\"%.17g\" Area=\"1e-4\" Damping=\"0\"/>\n"
        "<DRIVER ID=\"LeftDriver\" Type=\"Fixed\" TargetID=\"Left\" Value=\"1\"/>\n"
        "<DRIVER ID=\"RightDriver\" Type=\"Fixed\" TargetID=\"Right\" Value=\"1\"/>\n",
        springConstant, springConstant);
    return model(text, globalElement("StepType=\"WorldStep\"", "0 0 0", "1e-4"));
}

} // namespace

class TestMuscles : public QObject {
    Q_OBJECT

private:
    // Runs the spring-mass for 5 s with the given natural period; returns the oscillation
    // energy (kinetic + both springs, less the springs' constant preload share k·a²) relative to
    // its start, at the end, and the worst relative excursion along the way.
    static std::pair<double, double> springMassEnergy(double period) {
        const double omega = 2 * M_PI / period;
        const double k = omega * omega / 2; // two springs: ω² = 2k/m with m = 1
        const double l0 = 0.5, area = 1e-4;
        auto sim = load(springMass(k * l0 / area));
        if (!sim)
            return {NAN, NAN};
        const Body &ball = *sim->bodies()[0];
        auto energy = [&] {
            const double x = ball.position().x();
            const double left = x - l0, right = 2 - x - l0;
            return 0.5 * ball.linearVelocity().squaredNorm() +
                   0.5 * k * (left * left + right * right) - k * 0.25;
        };
        const double e0 = energy();
        double worst = 0;
        while (sim->time() < 5 - 1e-9) {
            sim->step();
            worst = std::max(worst, std::abs(energy() / e0 - 1));
        }
        return {energy() / e0, worst};
    }

private slots:
    void isometricForceAtOptimalLengthIsPcaTimesStressTimesActivation() {
        const double expected = 0.6 * 0.001 * 300000; // 180 N
        // MinettiAlexander: no elasticity, so at once.
        Rig ma = makeRig(minettiAlexander(MuscleType::MinettiAlexander), 0.35);
        ma.muscle->setActivation(0.6, 1e-4);
        QVERIFY2(near(ma.muscle->tension(), expected, 1e-12),
                 qPrintable(numbers(ma.muscle->tension(), expected)));

        // Extended: the fibre shortens onto the stiff tendon until it is isometric again, below
        // its slack parallel element, where Fce = a·F0.
        Rig ext = makeRig(minettiAlexander(MuscleType::MinettiAlexanderExtended), 0.35);
        ext.hold(0.6, 1e-4, 2000);
        auto *e = static_cast<MinettiAlexanderExtendedMuscle *>(ext.muscle.get());
        QVERIFY2(near(e->tension(), expected, 1e-6), qPrintable(numbers(e->tension(), expected)));
        QVERIFY(e->fibreLength() < 0.1 && e->parallelForce() == 0);
        QVERIFY(std::abs(e->contractileVelocity()) < 1e-6);

        // Complete: the tendon (0.25 m, 1% strain at Fmax) stretches 1.5 mm, so the fibre sits
        // 1.5% short of optimal and f0 = Fmax(1 − 4·0.015²/1) = 0.9991 Fmax.
        // Starting where the passive forces balance (mac-start-fibre); GaitSym 2014's start is
        // tested in startingFibreLengthIsGaitSym2014sMidpoint.
        MuscleDescription cd = minettiAlexander(MuscleType::MinettiAlexanderComplete);
        cd.serialStrainAtFmax = 0.01;
        Rig complete = makeRig(cd, 0.35, correctionSet({Correction::MacStartFibre}));
        complete.hold(0.6, 1e-4, 5000);
        auto *c = static_cast<MinettiAlexanderCompleteMuscle *>(complete.muscle.get());
        // GaitSym 2014's tolerance of 1e-8 m on lpe leaves a force residual of up to
        // a·F0·(1 + 1/k)/VMax·1e-8/dt = 180·6.88·1e-4 = 0.12 N ("err"); here it stops at 0.03 N.
        const double lpe = c->state().lpe;
        const double lengthCorrected = 0.6 * 300 * (1 - 4 * std::pow(lpe / 0.1 - 1, 2) / 1);
        QVERIFY(std::abs(c->residual()) < 0.12);
        QVERIFY2(std::abs(c->tension() + c->residual() - lengthCorrected) < 1e-6,
                 qPrintable(numbers(c->tension() + c->residual(), lengthCorrected)));
        QVERIFY2(near(lpe, 0.1 - 0.0015, 0.002), qPrintable(numbers(lpe, 0.0985)));
        QVERIFY2(std::abs(c->tension() - 180 * (1 - 9e-4)) < 0.05,
                 qPrintable(numbers(c->tension(), 179.838)));

        // UGM: act → stim; Fse = a·fiso·Fmax with fiso = 1 − ((lce/lopt − 1)/0.5)²; the tendon
        // (25 kN/m) takes 150 N·0.986/25000 ≈ 5.9 mm, so fiso ≈ 1 − (0.059/0.5)² ≈ 0.986.
        MuscleDescription ud = umberger();
        Rig ugm = makeRig(ud, 0.35);
        ugm.hold(0.6, 1e-4, 30000);
        auto *u = static_cast<UmbergerGerritsenMartinMuscle *>(ugm.muscle.get());
        QVERIFY2(near(u->activation(), 0.6, 1e-9), qPrintable(numbers(u->activation(), 0.6)));
        const double fiso = 1 - std::pow((u->fibreLength() / 0.1 - 1) / 0.5, 2);
        QVERIFY2(near(u->tension(), 0.6 * 250 * fiso, 1e-5),
                 qPrintable(numbers(u->tension(), 0.6 * 250 * fiso)));
        QVERIFY2(near(u->tension(), 147.9, 2e-3), qPrintable(numbers(u->tension(), 147.9)));
    }

    void minettiAlexanderForceVelocityAtFourSpeeds() {
        // Strap velocity −VMax, −VMax/4, 0 and +VMax/2 (lengthening), each from 0.35 m.
        const double h = 1e-3;
        struct Case {
            double velocity, ratio;
        } cases[] = {
            {-1.0, 0.0},                                     // (1 − 1)/(1 + 1/k)
            {-0.25, 0.75 / (1 + 0.25 / 0.17)},               // 0.3035714…
            {0.0, 1.0},                                      // isometric
            {0.5, 1.8 - 0.8 * 0.5 / (1 + 7.56 * 0.5 / 0.17)} // 1.7827848…
        };
        const double byHand[] = {0.0, 0.3035714, 1.0, 1.7827848};
        for (int i = 0; i < 4; ++i) {
            Rig rig = makeRig(minettiAlexander(MuscleType::MinettiAlexander), 0.35);
            rig.moveTo(0.35 + cases[i].velocity * h, h);
            rig.muscle->setActivation(0.5, h);
            const double expected = 0.5 * 300 * cases[i].ratio;
            QVERIFY2(std::abs(rig.muscle->tension() - expected) < 1e-9,
                     qPrintable(numbers(rig.muscle->tension(), expected)));
            QVERIFY(std::abs(cases[i].ratio - byHand[i]) < 1e-7);
            QVERIFY(std::abs(MinettiAlexanderMuscle::forceVelocity(-cases[i].velocity, 0.17) -
                             byHand[i]) < 1e-7);
        }
        // Beyond VMax the curve is flat: no force shortening, 1.8 F0 lengthening.
        QCOMPARE(MinettiAlexanderMuscle::forceVelocity(2, 0.17), 0.0);
        QCOMPARE(MinettiAlexanderMuscle::forceVelocity(-2, 0.17), 1.8);
    }

    void elasticElementsFollowLinearAndSquareStrainModels() {
        // Complete: Fmax 300 N, tendon 0.2 m at 4% and fibre 0.1 m at 30% strain at Fmax.
        // Half those strains: Linear gives Fmax/2 = 150 N, Square (ε/εmax)²·Fmax = 75 N.
        for (auto [serial, parallel] : {std::pair{StrainModel::Linear, StrainModel::Linear},
                                        std::pair{StrainModel::Square, StrainModel::Linear},
                                        std::pair{StrainModel::Linear, StrainModel::Square}}) {
            MuscleDescription d = minettiAlexander(MuscleType::MinettiAlexanderComplete);
            d.tendonLength = 0.2;
            d.serialStrainAtFmax = 0.04;
            d.parallelStrainAtFmax = 0.3;
            d.serialStrainModel = serial;
            d.parallelStrainModel = parallel;
            // With mac-serial-strain the serial element follows SerialStrainModel; GaitSym 2014
            // (the default) gave it the parallel element's model.
            Rig rig = makeRig(d, 0.3, correctionSet({Correction::MacSerialStrain}));
            Rig rig2014 = makeRig(d, 0.3);
            auto *c = static_cast<MinettiAlexanderCompleteMuscle *>(rig.muscle.get());
            auto *c2014 = static_cast<MinettiAlexanderCompleteMuscle *>(rig2014.muscle.get());
            const double serialExpected = serial == StrainModel::Linear ? 150 : 75;
            const double parallelExpected = parallel == StrainModel::Linear ? 150 : 75;
            QVERIFY2(
                near(c->serialElement().forceAtExtension(0.02 * 0.2), serialExpected, 1e-12),
                qPrintable(numbers(c->serialElement().forceAtExtension(0.004), serialExpected)));
            QVERIFY2(near(c2014->serialElement().forceAtExtension(0.02 * 0.2), parallelExpected,
                          1e-12),
                     qPrintable(numbers(c2014->serialElement().forceAtExtension(0.004),
                                        parallelExpected)));
            for (auto *m : {c, c2014}) {
                QVERIFY(near(m->parallelElement().forceAtExtension(0.15 * 0.1), parallelExpected,
                             1e-12));
                QVERIFY(near(m->serialElement().forceAtExtension(0.04 * 0.2), 300, 1e-12));
                QCOMPARE(m->serialElement().forceAtExtension(-0.001), 0.0);
            }
        }

        // UGM (Fmax 250 N), stretched 10 mm beyond tendon + lopt at the start: the stretch is
        // shared so the two elements balance, and that is the first tension.
        //  Linear: kse = 250/(0.04·0.25) = 25000, kpe = 250/(0.3·0.1) = 8333.3 N/m, so the
        //  tendon takes 10 mm·kpe/(kpe + kse) = 2.5 mm: 62.5 N.
        //  Square: x_se/x_pe = √(kpe/kse) = 0.01/0.03, the tendon takes 2.5 mm:
        //  250·(2.5/10)² = 15.625 N.
        for (auto [strain, tension] :
             {std::pair{StrainModel::Linear, 62.5}, std::pair{StrainModel::Square, 15.625}}) {
            MuscleDescription d = umberger();
            d.serialStrainModel = strain;
            d.parallelStrainModel = strain;
            Rig rig = makeRig(d, 0.36);
            auto *u = static_cast<UmbergerGerritsenMartinMuscle *>(rig.muscle.get());
            QVERIFY2(near(u->fibreLength(), 0.1075, 1e-9),
                     qPrintable(numbers(u->fibreLength(), 0.1075)));
            rig.muscle->setActivation(0.5, 1e-4);
            QVERIFY2(near(u->tension(), tension, 1e-9), qPrintable(numbers(u->tension(), tension)));
            QVERIFY(near(u->parallelForce(), tension, 1e-9));
            const double half = strain == StrainModel::Linear ? 125 : 62.5;
            QVERIFY(near(u->serialElement().forceAtExtension(0.02 * 0.25), half, 1e-12));
            QVERIFY(near(u->parallelElement().forceAtExtension(0.15 * 0.1), half, 1e-12));
        }
    }

    void tendonLengthMinusOneGivesZeroInitialTendonStrain() {
        // Strap 0.35 m, FibreLength 0.1 m: the tendon's slack length is 0.25 m and it starts
        // at exactly that length.
        Rig ext = makeRig(minettiAlexander(MuscleType::MinettiAlexanderExtended), 0.35);
        auto *e = static_cast<MinettiAlexanderExtendedMuscle *>(ext.muscle.get());
        QVERIFY(near(e->serialSlackLength(), 0.25, 1e-14));
        QVERIFY(std::abs(e->serialLength() - e->serialSlackLength()) < 1e-15);
        QVERIFY(near(e->fibreLength(), 0.1, 1e-14));
        ext.muscle->setActivation(0, 1e-4);
        QVERIFY(std::abs(e->tension()) < 1e-9);

        // (MinettiAlexanderComplete starts with a slack tendon only with mac-start-fibre.)
        Rig complete = makeRig(minettiAlexander(MuscleType::MinettiAlexanderComplete), 0.35,
                               correctionSet({Correction::MacStartFibre}));
        auto *c = static_cast<MinettiAlexanderCompleteMuscle *>(complete.muscle.get());
        QVERIFY(near(c->serialElement().slackLength, 0.25, 1e-14));
        QVERIFY(std::abs(c->state().lse - c->serialElement().slackLength) < 1e-15);
        // Its stiffness follows from the resolved length: 300 N/(0.06·0.25 m) = 20 kN/m.
        QVERIFY(near(c->serialElement().stiffness, 20000, 1e-12));

        MuscleDescription ud = umberger();
        ud.tendonLength = -1;
        Rig ugm = makeRig(ud, 0.35);
        auto *u = static_cast<UmbergerGerritsenMartinMuscle *>(ugm.muscle.get());
        QVERIFY(near(u->serialElement().slackLength, 0.25, 1e-14));
        QVERIFY(near(u->fibreLength(), 0.1, 1e-14));
        ugm.muscle->setActivation(0.5, 1e-4);
        QVERIFY(std::abs(u->tension()) < 1e-9);
    }

    void activationKineticsReach63PercentInTheirTimeConstant() {
        const double h = 1e-5, rise = 1 - std::exp(-1.0), fall = std::exp(-1.0);
        // Extended: τact = 80 − 0.47·0.5 = 79.765 ms, τdeact = 90 − 0.56·0.5 = 89.72 ms.
        MuscleDescription ed = minettiAlexander(MuscleType::MinettiAlexanderExtended);
        ed.activationKinetics = true;
        Rig ext = makeRig(ed, 0.35);
        ext.hold(1, h, int(std::lround(0.079765 / h)));
        QVERIFY2(std::abs(ext.muscle->activation() - rise) < 1.5e-3,
                 qPrintable(numbers(ext.muscle->activation(), rise)));
        ext.hold(1, h, 200000); // 2 s: fully active
        ext.hold(0, h, int(std::lround(0.08972 / h)));
        QVERIFY2(std::abs(ext.muscle->activation() - fall) < 1.5e-3,
                 qPrintable(numbers(ext.muscle->activation(), fall)));

        // Complete: τact = 50 + 20·0.5 = 60 ms; τdeact = 70 + 40·0.5 = 90 ms, and the
        // stimulation floor 0.001 makes the fall rate 1/τdeact + 0.001·(1/τact − 1/τdeact).
        MuscleDescription cd = minettiAlexander(MuscleType::MinettiAlexanderComplete);
        cd.activationKinetics = true;
        cd.fastTwitchProportion = 0.5;
        cd.tActivationA = 0.05;
        cd.tActivationB = 0.02;
        cd.tDeactivationA = 0.07;
        cd.tDeactivationB = 0.04;
        Rig complete = makeRig(cd, 0.35);
        auto *c = static_cast<MinettiAlexanderCompleteMuscle *>(complete.muscle.get());
        QVERIFY(near(c->activationTimeConstant(), 0.06, 1e-12));
        QVERIFY(near(c->deactivationTimeConstant(), 0.09, 1e-12));
        complete.hold(1, h, 6000);
        QVERIFY2(std::abs(c->activation() - rise) < 1.5e-3,
                 qPrintable(numbers(c->activation(), rise)));
        cd.startActivation = 1;
        Rig falling = makeRig(cd, 0.35);
        falling.hold(0, h, 9000);
        const double rate = 1 / 0.09 + 0.001 * (1 / 0.06 - 1 / 0.09);
        const double expected = 0.001 + 0.999 * std::exp(-rate * 0.09);
        QVERIFY2(std::abs(falling.muscle->activation() - expected) < 1.5e-3,
                 qPrintable(numbers(falling.muscle->activation(), expected)));
        QVERIFY(std::abs(expected - fall) < 1e-3);

        // StartActivation -1: the first stimulation is taken as it is.
        cd.startActivation = -1;
        Rig first = makeRig(cd, 0.35);
        first.muscle->setActivation(0.7, h);
        QCOMPARE(first.muscle->activation(), 0.7);
        // A linear rate limit: 10 per second reaches 0.5 in 50 ms; stimulation limited to 1.
        MuscleDescription rd = minettiAlexander(MuscleType::MinettiAlexanderComplete);
        rd.activationRate = 10;
        Rig rate10 = makeRig(rd, 0.35);
        rate10.hold(3, 1e-3, 50);
        QVERIFY2(std::abs(rate10.muscle->activation() - 0.5) < 1e-9,
                 qPrintable(numbers(rate10.muscle->activation(), 0.5)));
        rate10.hold(3, 1e-3, 100);
        QCOMPARE(rate10.muscle->activation(), 1.0);
    }

    void ugmHeatRatesMatchTheirEquationsAtThreeOperatingPoints() {
        // FT 40%, vmax_FT 12 lopt/s. By hand: Ȧ = 1.28·40 + 25 = 76.2 W/kg;
        // vmax_ST = 12·0.05^0.3 = 4.885086; α_S(ST) = 4·25/4.885086 = 20.47047;
        // α_S(FT) = 153/12 = 12.75; α_L = 4·α_S(ST) = 81.88188; mass 0.10597 kg. (The
        // paper's percentage, with ugm-heat; GaitSym 2014's proportion is tested below.)
        Rig rig = makeRig(umberger(), 0.35, correctionSet({Correction::UgmHeat}));
        auto *u = static_cast<UmbergerGerritsenMartinMuscle *>(rig.muscle.get());
        QVERIFY(near(u->activationMaintenanceCoefficient(), 76.2, 1e-12));
        QVERIFY(near(u->mass(), 0.10597, 1e-12));

        // 1. Isometric at optimal length, fully active (u = a = 1): Ȧ only.
        auto r = u->energyRates(1, 1, 0.1, 0, 1, 250);
        QVERIFY(near(r.activationMaintenance, 76.2, 1e-9));
        QCOMPARE(r.shorteningLengthening, 0.0);
        QCOMPARE(r.work, 0.0);
        QVERIFY(near(u->metabolicPowerFrom(r), 76.2 * 1.5 * 0.10597, 1e-9));

        // 2. Shortening at 2 lopt/s at 0.9 lopt, u = 0.5 rising above a = 0.4: ea = u = 0.5,
        //    Ȧ = 76.2·0.5^0.6 = 50.27329; Ṡ = (20.47047·2·0.6 + 12.75·2·0.4)·0.5² = 8.691141.
        r = u->energyRates(0.5, 0.4, 0.09, -0.2, 0.96, 100);
        QVERIFY2(near(r.activationMaintenance, 50.27329, 1e-6),
                 qPrintable(numbers(r.activationMaintenance, 50.27329)));
        QVERIFY2(near(r.shorteningLengthening, 8.691141, 1e-6),
                 qPrintable(numbers(r.shorteningLengthening, 8.691141)));
        QVERIFY(near(r.work, 0.2 * 100 / 0.10597, 1e-12)); // positive work: 188.7 W/kg
        QVERIFY(near(u->metabolicPowerFrom(r), ((50.27329 + 8.691141) * 1.5) * 0.10597 + 20, 1e-6));
        //    Past vmax_ST (6 lopt/s) the slow fibres' share stops at α_S(ST)·vmax_ST·ea² =
        //    100·0.25 = 25: Ṡ = 25·0.6 + 12.75·6·0.25·0.4 = 22.65.
        r = u->energyRates(0.5, 0.4, 0.09, -0.6, 1, 0);
        QVERIFY2(near(r.shorteningLengthening, 22.65, 1e-9),
                 qPrintable(numbers(r.shorteningLengthening, 22.65)));

        // 3. Lengthening at 1 lopt/s at 1.1 lopt (fiso = 1 − (0.1/0.5)² = 0.96), u = 0.2
        //    falling below a = 0.6: ea = 0.4; Ȧ = (0.4 + 0.6·0.96)·76.2·0.4^0.6 = 42.91813;
        //    L̇ = 81.88188·1·0.96·0.4 = 31.44264; the negative work is not refunded.
        r = u->energyRates(0.2, 0.6, 0.11, 0.1, 0.96, 100);
        QVERIFY2(near(r.activationMaintenance, 42.91813, 1e-6),
                 qPrintable(numbers(r.activationMaintenance, 42.91813)));
        QVERIFY2(near(r.shorteningLengthening, 31.44264, 1e-6),
                 qPrintable(numbers(r.shorteningLengthening, 31.44264)));
        const double heat = (42.91813 + 31.44264) * 1.5 * 0.10597;
        QVERIFY(near(u->metabolicPowerFrom(r), heat, 1e-6));
        MuscleDescription reverse = umberger();
        reverse.allowReverseWork = true;
        reverse.aerobic = false;
        Rig reverseRig = makeRig(reverse, 0.35, correctionSet({Correction::UgmHeat}));
        auto *ur = static_cast<UmbergerGerritsenMartinMuscle *>(reverseRig.muscle.get());
        const double anaerobic = (42.91813 + 31.44264) * 0.10597 - 0.1 * 100;
        QVERIFY2(near(ur->metabolicPowerFrom(ur->energyRates(0.2, 0.6, 0.11, 0.1, 0.96, 100)),
                      anaerobic, 1e-6),
                 qPrintable(numbers(
                     ur->metabolicPowerFrom(ur->energyRates(0.2, 0.6, 0.11, 0.1, 0.96, 100)),
                     anaerobic)));
    }

    void ugmHeatRatesUseTheProportionAsGaitSym2014Did() {
        // GaitSym 2014 (no ugm-heat) puts the proportion 0.4 where the paper has 40%:
        // Ȧ = 1.28·0.4 + 25 = 25.512 W/kg, and the shortening heat is weighted 1 − 0.004 slow
        // and 0.004 fast. At point 2 above (u 0.5, a 0.4, 2 lopt/s shortening at 0.9 lopt):
        // Ȧ = 25.512·0.5^0.6; Ṡ = (α_S(ST)·2·0.996 + 12.75·2·0.004)·0.5².
        Rig rig = makeRig(umberger(), 0.35);
        auto *u = static_cast<UmbergerGerritsenMartinMuscle *>(rig.muscle.get());
        QVERIFY(near(u->activationMaintenanceCoefficient(), 25.512, 1e-12));
        const double slowShortening = 4 * 25 / (12 * std::pow(0.05, 0.3));
        const auto r = u->energyRates(0.5, 0.4, 0.09, -0.2, 0.96, 100);
        const double maintenance = 25.512 * std::pow(0.5, 0.6);
        const double shortening = (slowShortening * 2 * 0.996 + 12.75 * 2 * 0.004) * 0.25;
        QVERIFY2(near(r.activationMaintenance, maintenance, 1e-12),
                 qPrintable(numbers(r.activationMaintenance, maintenance)));
        QVERIFY2(near(r.shorteningLengthening, shortening, 1e-12),
                 qPrintable(numbers(r.shorteningLengthening, shortening)));
    }

    void completeStartsHalfwayAsGaitSym2014Did() {
        // Strap 0.35 m, tendon slack 0.25 m (TendonLength -1), FibreLength 0.1 m, Width 1: the
        // shortest fibre is 0.1·(1 − 1/2) = 0.05 m and the longest 0.35 − 0.25 = 0.1 m, so
        // GaitSym 2014 starts at 0.075 m and the first step's fibre velocity is
        // (lpe − 0.075)/h. mac-start-fibre starts where the passive forces balance: 0.1 m.
        const double h = 1e-4;
        MuscleDescription d = minettiAlexander(MuscleType::MinettiAlexanderComplete);
        Rig gaitsym2014 = makeRig(d, 0.35);
        Rig corrected = makeRig(d, 0.35, correctionSet({Correction::MacStartFibre}));
        auto *a = static_cast<MinettiAlexanderCompleteMuscle *>(gaitsym2014.muscle.get());
        auto *b = static_cast<MinettiAlexanderCompleteMuscle *>(corrected.muscle.get());
        QCOMPARE(a->state().lpe, 0.075);
        QVERIFY(near(b->state().lpe, 0.1, 1e-14));
        gaitsym2014.muscle->setActivation(0.5, h);
        corrected.muscle->setActivation(0.5, h);
        QVERIFY2(near(a->state().vce, (a->state().lpe - 0.075) / h, 1e-12),
                 qPrintable(numbers(a->state().vce, (a->state().lpe - 0.075) / h)));
        QVERIFY(near(b->state().vce, (b->state().lpe - 0.1) / h, 1e-9));
        // The spike: the fibre is pulled out towards its balance at hundreds of m/s.
        QVERIFY2(a->state().vce > 10, qPrintable(QString::number(a->state().vce)));
        QVERIFY(std::abs(b->state().vce) < 1);
        // InitialFibreLength decides the start in both modes.
        d.initialFibreLength = 0.09;
        Rig given = makeRig(d, 0.35);
        QCOMPARE(static_cast<MinettiAlexanderCompleteMuscle *>(given.muscle.get())->state().lpe,
                 0.09);
    }

    void completePmechIsMinusTensionTimesVelocityAsGaitSym2014Wrote() {
        // The dump's PMECH (column 25 of 26) beside tension (22) and velocity (24).
        auto pmech = [&](const CorrectionSet &corrections) {
            MuscleDescription d = minettiAlexander(MuscleType::MinettiAlexanderComplete);
            Rig rig = makeRig(d, 0.35, corrections);
            rig.hold(0.5, 1e-4, 100);
            rig.moveTo(0.352, 1e-4); // lengthening at 20 m/s
            rig.muscle->setActivation(0.5, 1e-4);
            std::string row;
            rig.muscle->dumpRow(row, 0);
            const QStringList columns = QString::fromStdString(row).split('\t');
            return std::array<double, 3>{columns[21].toDouble(), columns[23].toDouble(),
                                         columns[24].toDouble()};
        };
        const auto [tension, velocity, gaitsym2014] = pmech({});
        const auto corrected = pmech(correctionSet({Correction::MacPmechSign}));
        QVERIFY(tension > 1 && std::abs(velocity - 20) < 1e-9);
        QCOMPARE(gaitsym2014, -tension * velocity);
        QCOMPARE(corrected[2], velocity * tension);
        QCOMPARE(corrected[0], tension);
    }

    void extendedWithoutParallelSpringSpikesOnItsFirstStepAsGaitSym2014Did() {
        // No parallel spring: GaitSym 2014 takes the first step's fibre velocity against a
        // previous fibre length of −1 m, vce = (lpe + 1)/h ≈ 1.1e4 m/s, and does not cap the
        // lengthening force: Fce = a·F0·(1.8 − 0.8(1 + v)/(1 − 7.56 v/k)), v = −vce/VMax, just
        // above the capped 1.8·a·F0 = 270 N (F0 300 N, a 0.5, VMax 1 m/s, k 0.17).
        // mae-first-step starts from the starting fibre length (0.1 m) and caps at VMax.
        const double h = 1e-4, a = 0.5, f0 = 300, k = 0.17;
        MuscleDescription d = minettiAlexander(MuscleType::MinettiAlexanderExtended);
        d.parallelStrainAtFmax = 0;
        Rig gaitsym2014 = makeRig(d, 0.35);
        Rig corrected = makeRig(d, 0.35, correctionSet({Correction::MaeFirstStep}));
        auto *e = static_cast<MinettiAlexanderExtendedMuscle *>(gaitsym2014.muscle.get());
        auto *c = static_cast<MinettiAlexanderExtendedMuscle *>(corrected.muscle.get());
        QVERIFY(near(e->fibreLength(), 0.1, 1e-14));
        gaitsym2014.muscle->setActivation(a, h);
        corrected.muscle->setActivation(a, h);
        QVERIFY2(near(e->contractileVelocity(), (e->fibreLength() + 1) / h, 1e-12),
                 qPrintable(numbers(e->contractileVelocity(), (e->fibreLength() + 1) / h)));
        const double v = -e->contractileVelocity() / 1.0;
        const double uncapped = a * f0 * (1.8 - 0.8 * (1 + v) / (1 - 7.56 * v / k));
        QVERIFY2(near(e->tension(), uncapped, 1e-9), qPrintable(numbers(e->tension(), uncapped)));
        QVERIFY(e->tension() > 1.8 * a * f0 + 1);
        // Corrected: no spike (the fibre barely moves from 0.1 m) and never above 1.8·a·F0.
        QVERIFY2(std::abs(c->contractileVelocity()) < 10,
                 qPrintable(QString::number(c->contractileVelocity())));
        QVERIFY(c->tension() <= 1.8 * a * f0 + 1e-9);
        // With a parallel spring both modes start alike.
        MuscleDescription p = minettiAlexander(MuscleType::MinettiAlexanderExtended);
        Rig withSpring = makeRig(p, 0.35);
        Rig withSpringCorrected = makeRig(p, 0.35, correctionSet({Correction::MaeFirstStep}));
        withSpring.muscle->setActivation(a, h);
        withSpringCorrected.muscle->setActivation(a, h);
        QCOMPARE(withSpring.muscle->tension(), withSpringCorrected.muscle->tension());
    }

    void dampedSpringTensionFollowsStrainAndStrainRate() {
        MuscleDescription d;
        d.type = MuscleType::DampedSpring;
        d.id = "S";
        d.unloadedLength = 1;
        d.springConstant = 1000;
        d.area = 0.01;
        d.damping = 50;
        // Lengthening 1.15 → 1.2 m in 0.1 s: (1000·0.2 + 50·0.5)·0.01·0.8 = 1.8 N.
        Rig rig = makeRig(d, 1.15);
        rig.moveTo(1.2, 0.1);
        rig.muscle->setActivation(0.8, 0.1);
        QVERIFY2(near(rig.muscle->tension(), 1.8, 1e-12),
                 qPrintable(numbers(rig.muscle->tension(), 1.8)));
        QCOMPARE(rig.muscle->metabolicPower(), 0.0);
        // Shortening 1.25 → 1.05 m in 0.1 s: 50 − 100 < 0 kPa, and a spring cannot push.
        rig.moveTo(1.25, 0.1);
        rig.moveTo(1.05, 0.1);
        rig.muscle->setActivation(1, 0.1);
        QCOMPARE(rig.muscle->tension(), 0.0);
        // Slack: no tension, however fast it lengthens.
        rig.moveTo(0.5, 0.1);
        rig.moveTo(0.9, 0.1);
        rig.muscle->setActivation(1, 0.1);
        QCOMPARE(rig.muscle->tension(), 0.0);
    }

    void undampedSpringMassKeepsItsEnergyWithALongPeriod() {
        // T = 4 s: the one-step tension lag gains exp(h·ω²·t) − 1 = 0.12% over 5 s.
        auto [end, worst] = springMassEnergy(4);
        QVERIFY2(worst < 0.005, qPrintable(QString::number(worst)));
        const double lag = std::exp(1e-4 * std::pow(2 * M_PI / 4, 2) * 5) - 1;
        QVERIFY2(std::abs(end - 1 - lag) < 0.5 * lag, qPrintable(numbers(end - 1, lag)));
    }

    void undampedSpringMassGainsEnergyAsTheTensionLagPredicts() {
        // T = 0.5 s: ω² = 157.9/s², predicted gain exp(1e-4·157.9·5) − 1 = 8.2%.
        auto [end, worst] = springMassEnergy(0.5);
        const double predicted = std::exp(1e-4 * std::pow(2 * M_PI / 0.5, 2) * 5) - 1;
        QVERIFY2(std::abs((end - 1) - predicted) < 0.1 * predicted,
                 qPrintable(numbers(end - 1, predicted)));
        QVERIFY(worst > 0.07);
    }
};

GAITSYM_REGISTER_TEST(TestMuscles)
#include "tst_muscles.moc"
