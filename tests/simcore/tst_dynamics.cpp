// SPDX-License-Identifier: GPL-3.0-or-later
// Free fall, pendulum period and energy conservation against their analytic solutions.
#include "TestModels.h"
#include "TestRegistry.h"

#include "model/joints/HingeJoint.h"

#include <cmath>

using namespace gaitsym;
using namespace gaitsym::test;

class TestDynamics : public QObject {
    Q_OBJECT

private:
    // A slender rod pendulum on a World hinge along Y, pivot d above the COM.
    static std::string pendulum(double startAngle, const std::string &step = "1e-4")
    {
        const double d = 0.5;
        char body[1024];
        std::snprintf(body, sizeof body,
                      "<BODY ID=\"Ball\" Mass=\"2\" MOI=\"0.2 0.2 0.01 0 0 0\" "
                      "Quaternion=\"%.17gr 0 1 0\" Position=\"World 0 0 1 0 0 %.17g\" "
                      "LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
                      "<JOINT ID=\"Pivot\" Type=\"Hinge\" Body1ID=\"Ball\" Body2ID=\"World\" "
                      "HingeAnchor=\"World 0 0 1\" HingeAxis=\"World 0 1 0\"/>\n",
                      startAngle, d);
        return model(body, globalElement("StepType=\"WorldStep\"", "0 0 -9.81", step));
    }

private slots:
    void freeFallMatchesSemiImplicitEuler()
    {
        auto sim = load(model("<BODY ID=\"Ball\" Mass=\"1\" MOI=\"0.1 0.1 0.1 0 0 0\" "
                              "Position=\"0 0 100\" Quaternion=\"1 0 0 0\" "
                              "LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"));
        QVERIFY(sim);
        const double g = 9.81, h = 1e-4;
        const long long n = 10000;
        run(*sim, n);
        const double t = n * h;
        const double drop = 100 - sim->bodies()[0]->position().z();
        // ODE's semi-implicit Euler: x_n = ½ g h² n (n + 1) = ½ g t (t + h).
        const double euler = 0.5 * g * t * (t + h);
        QVERIFY2(std::abs(drop - euler) / euler < 1e-9, qPrintable(QString::number(drop, 'g', 17)));
        // And the exact ½ g t² to within the first-order error h/t.
        const double exact = 0.5 * g * t * t;
        QVERIFY(std::abs(drop - exact) / exact <= h / t * 1.0000001);
        QVERIFY(std::abs(drop - exact) / exact > 0.5 * h / t); // the O(h) term is really there
    }

    void pendulumPeriodMatchesSmallAngleTheory()
    {
        auto sim = load(pendulum(0.05));
        QVERIFY(sim);
        auto *hinge = static_cast<HingeJoint *>(sim->joints()[0].get());
        // Time of successive upward zero crossings of the angle.
        std::vector<double> crossings;
        double previous = hinge->angle();
        for (int i = 0; i < 100000 && crossings.size() < 4; ++i) {
            sim->step();
            const double a = hinge->angle();
            if (previous < 0 && a >= 0)
                crossings.push_back(sim->time() - sim->stepSize() * a / (a - previous));
            previous = a;
        }
        QCOMPARE(crossings.size(), size_t(4));
        const double period = (crossings[3] - crossings[0]) / 3;
        const double m = 2, d = 0.5, I = 0.2 + m * d * d, g = 9.81;
        const double theory = 2 * M_PI * std::sqrt(I / (m * g * d));
        QVERIFY2(std::abs(period - theory) / theory < 0.005,
                 qPrintable(QString("period %1 theory %2").arg(period).arg(theory)));
    }

    void frictionlessPendulumConservesEnergy()
    {
        auto sim = load(pendulum(1.0));
        QVERIFY(sim);
        const Body &b = *sim->bodies()[0];
        auto energy = [&] {
            const Eigen::Vector3d v = b.linearVelocity(), w = b.angularVelocity();
            return 0.5 * b.mass() * v.squaredNorm() + 0.5 * w.dot(b.worldInertia() * w) +
                   b.mass() * 9.81 * b.position().z();
        };
        const double e0 = energy();
        // The energy that can be exchanged: the drop from the start to the bottom.
        const double swing = 2 * 9.81 * 0.5 * (1 - std::cos(1.0));
        double worst = 0;
        for (int i = 0; i < 100000; ++i) {
            sim->step();
            worst = std::max(worst, std::abs(energy() - e0));
        }
        QCOMPARE(sim->time() > 9.9999, true);
        QVERIFY2(worst / std::abs(e0) < 1e-3, qPrintable(QString::number(worst / e0)));
        QVERIFY2(worst / swing < 1e-3, qPrintable(QString::number(worst / swing)));
    }
};

GAITSYM_REGISTER_TEST(TestDynamics)
#include "tst_dynamics.moc"
