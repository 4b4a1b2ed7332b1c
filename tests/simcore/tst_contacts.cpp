// SPDX-License-Identifier: GPL-3.0-or-later
// Contacts: resting heights, friction on a slope, and how geom parameters combine.
#include "TestModels.h"
#include "TestRegistry.h"

#include <cmath>

using namespace gaitsym;
using namespace gaitsym::test;

class TestContacts : public QObject {
    Q_OBJECT

private:
    static std::string dropSphere(const std::string &geomExtra)
    {
        return model(R"(<ENVIRONMENT Plane="0 0 1 0"/>
<BODY ID="Ball" Mass="2" MOI="0.008 0.008 0.008 0 0 0" Position="0 0 0.3" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<GEOM ID="Foot" Type="Sphere" BodyID="Ball" Position="Ball 0 0 0" Quaternion="Ball 1 0 0 0"
 Radius="0.1" )" + geomExtra +
                     "/>\n");
    }

    // A box on a plane tilted by theta about Y (downhill is +X).
    static std::string slope(double theta, const std::string &mu)
    {
        const double s = std::sin(theta), c = std::cos(theta);
        char text[2048];
        // The box sits on the plane, rotated with it, its centre half a height above it.
        std::snprintf(text, sizeof text,
                      "<ENVIRONMENT Plane=\"%.17g 0 %.17g 0\"/>\n"
                      "<BODY ID=\"Ball\" Mass=\"1\" MOI=\"0.01 0.01 0.01 0 0 0\" "
                      "Position=\"%.17g 0 %.17g\" Quaternion=\"%.17gr 0 1 0\" "
                      "LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n"
                      "<GEOM ID=\"Block\" Type=\"Box\" BodyID=\"Ball\" Position=\"Ball 0 0 0\" "
                      "Quaternion=\"Ball 1 0 0 0\" Dimensions=\"0.2 0.2 0.1\" Mu=\"%s\"/>\n",
                      s, c, 0.0499 * s, 0.0499 * c, theta, mu.c_str());
        return model(text);
    }

private slots:
    void sphereComesToRestAtItsRadius()
    {
        auto sim = load(dropSphere(""));
        QVERIFY(sim);
        run(*sim, 20000);
        const double z = sim->bodies()[0]->position().z();
        const double layer = 0.001;
        QVERIFY2(z <= 0.1 + 1e-9 && z >= 0.1 - layer - 1e-6, qPrintable(QString::number(z, 'g', 17)));
        QVERIFY(std::abs(sim->bodies()[0]->linearVelocity().z()) < 1e-6);
    }

    void springyContactSinksByWeightOverStiffness()
    {
        // k = 20000 N/m, so a 2 kg ball sinks m g / k = 0.981 mm beyond the surface layer.
        auto sim = load(dropSphere("SpringConstant=\"20000\" DampingConstant=\"200\""));
        QVERIFY(sim);
        run(*sim, 30000);
        const double z = sim->bodies()[0]->position().z();
        const double expected = 0.1 - 2 * 9.81 / 20000;
        QVERIFY2(z < expected + 1e-5 && z > expected - 0.001 - 1e-5,
                 qPrintable(QString("z %1 expected %2").arg(z, 0, 'g', 12).arg(expected)));
        QVERIFY(z < 0.1 - 0.0009); // clearly below the rigid resting height
    }

    void infiniteFrictionHoldsABoxOnASlope()
    {
        const double theta = 20 * M_PI / 180;
        auto sim = load(slope(theta, "infinity"));
        QVERIFY(sim);
        const Eigen::Vector3d start = sim->bodies()[0]->position();
        run(*sim, 10000);
        const Eigen::Vector3d moved = sim->bodies()[0]->position() - start;
        QVERIFY2(std::abs(moved.x()) < 1e-4, qPrintable(QString::number(moved.x())));
    }

    void frictionlessBoxSlidesAtGSinTheta()
    {
        const double theta = 20 * M_PI / 180;
        auto sim = load(slope(theta, "0"));
        QVERIFY(sim);
        const Eigen::Vector3d start = sim->bodies()[0]->position();
        run(*sim, 100); // settle onto the plane
        const Eigen::Vector3d v0 = sim->bodies()[0]->linearVelocity();
        const Eigen::Vector3d p0 = sim->bodies()[0]->position();
        run(*sim, 10000);
        const double t = 1.0;
        const Eigen::Vector3d downhill(std::cos(theta), 0, -std::sin(theta));
        const double travelled = (sim->bodies()[0]->position() - p0).dot(downhill);
        const double expected = v0.dot(downhill) * t + 0.5 * 9.81 * std::sin(theta) * t * t;
        QVERIFY2(std::abs(travelled - expected) / expected < 0.01,
                 qPrintable(QString("travelled %1 expected %2").arg(travelled).arg(expected)));
        QVERIFY((p0 - start).norm() < 0.01);
    }

    void abortGeomEndsTheRun()
    {
        auto sim = load(dropSphere("Abort=\"true\""));
        QVERIFY(sim);
        runToEnd(*sim, 10000);
        QCOMPARE(sim->endReason(), std::string("Failed due to contact abort"));
        // Free fall from 0.2 m above contact: t = sqrt(2 * 0.2 / g) = 0.2019 s.
        QVERIFY2(std::abs(sim->time() - std::sqrt(2 * 0.2 / 9.81)) < 2e-3,
                 qPrintable(QString::number(sim->time())));
    }
};

GAITSYM_REGISTER_TEST(TestContacts)
#include "tst_contacts.moc"
