// SPDX-License-Identifier: GPL-3.0-or-later
// Straps: path lengths against hand-worked geometry (polylines, tangents and arcs over one or two
// cylinders), wrapping that engages and releases as a joint turns, and forces that sum to zero
// and do the virtual work of the length change.
#include "TestModels.h"
#include "TestRegistry.h"

#include "model/straps/CylinderWrapStrap.h"
#include "model/straps/TwoCylinderWrapStrap.h"

#include <cmath>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

// Contraction parameters of a MinettiAlexander muscle (the tests only use its strap).
const std::string muscleParameters = R"( Type="MinettiAlexander" PCA="0.0004" FibreLength="0.25"
 ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17")";

std::string body(const std::string &id, const std::string &position,
                 const std::string &quaternion = "1 0 0 0") {
    return "<BODY ID=\"" + id + "\" Mass=\"1\" MOI=\"0.01 0.01 0.01 0 0 0\" Position=\"" +
           position + "\" Quaternion=\"" + quaternion +
           "\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n";
}

// Loads the elements in zero gravity, with the first BODY as the fitness body.
std::unique_ptr<Simulation> loadWithoutGravity(const std::string &elements,
                                               const std::string &corrections = "none") {
    const size_t idStart = elements.find("ID=\"") + 4;
    const std::string firstBody = elements.substr(idStart, elements.find('"', idStart) - idStart);
    std::string global = globalElement("Corrections=\"" + corrections + "\"", "0 0 0");
    global.replace(global.find("\"Ball\""), 6, "\"" + firstBody + "\"");
    return load(model(elements, global));
}

Strap &strapOf(Simulation &sim, const std::string &muscleID) {
    for (const auto &m : sim.muscles())
        if (m->id() == muscleID)
            return m->strap();
    qFatal("no muscle %s", muscleID.c_str());
}

Body &bodyOf(Simulation &sim, const std::string &id) {
    for (const auto &b : sim.bodies())
        if (b->id() == id)
            return *b;
    qFatal("no body %s", id.c_str());
}

void setPose(Body &b, const Eigen::Vector3d &position, const Eigen::Quaterniond &orientation) {
    dBodySetPosition(b.odeBody(), position.x(), position.y(), position.z());
    const Eigen::Quaterniond q = orientation.normalized();
    const dQuaternion odeQ = {q.w(), q.x(), q.y(), q.z()};
    dBodySetQuaternion(b.odeBody(), odeQ);
}

// Turns a body rigidly by angle about the axis through pivot.
void rotateBody(Body &b, const Eigen::Vector3d &pivot, const Eigen::Vector3d &axis, double angle) {
    const Eigen::Quaterniond r(Eigen::AngleAxisd(angle, axis.normalized()));
    setPose(b, pivot + r * (b.position() - pivot), r * b.orientation());
}

double polylineLength(const std::vector<Eigen::Vector3d> &points) {
    double length = 0;
    for (size_t k = 1; k < points.size(); ++k)
        length += (points[k] - points[k - 1]).norm();
    return length;
}

Eigen::Vector3d totalDirection(const Strap &strap) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto &fp : strap.forcePoints())
        sum += fp.direction;
    return sum;
}

// The moment of the strap's unit-tension forces on one body about a point.
Eigen::Vector3d momentOn(const Strap &strap, const Body *b, const Eigen::Vector3d &pivot) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto &fp : strap.forcePoints())
        if (fp.body == b)
            sum += (fp.point - pivot).cross(fp.direction);
    return sum;
}

// Virtual work for a small rotation of one body about an axis through a pivot: the length
// change from central differences and the one the moments predict, dL/dθ = −axis · τ (the
// forces are −T ∇L, so their work T·(−dL) equals τ·dθ).
struct VirtualWork {
    double measured = 0, predicted = 0;
    bool agrees(double tolerance = 0.01) const {
        return std::abs(measured - predicted) <= tolerance * std::abs(measured) + 1e-9;
    }
    QString text() const {
        return QString("dL/dθ measured %1, predicted from the moments %2")
            .arg(measured, 0, 'g', 10)
            .arg(predicted, 0, 'g', 10);
    }
};

VirtualWork virtualWork(Strap &strap, Body &b, const Eigen::Vector3d &pivot,
                        const Eigen::Vector3d &axis) {
    const Eigen::Vector3d position = b.position();
    const Eigen::Quaterniond orientation = b.orientation();
    const double epsilon = 1e-6;
    VirtualWork w;
    strap.calculate(0);
    w.predicted = -axis.normalized().dot(momentOn(strap, &b, pivot));
    rotateBody(b, pivot, axis, epsilon);
    strap.calculate(0);
    const double plus = strap.length();
    setPose(b, position, orientation);
    rotateBody(b, pivot, axis, -epsilon);
    strap.calculate(0);
    const double minus = strap.length();
    setPose(b, position, orientation);
    strap.calculate(0);
    w.measured = (plus - minus) / (2 * epsilon);
    return w;
}

// A circle of radius r at the origin, passed anticlockwise from (−a, −b) to (a, −b) (b < r):
// two tangents √(d² − r²) and the arc π − 2 atan(b / a) − 2 acos(r / d) between them.
double symmetricWrapPlanarLength(double a, double b, double r) {
    const double d = std::hypot(a, b);
    return 2 * std::sqrt(d * d - r * r) + r * (M_PI - 2 * std::atan(b / a) - 2 * std::acos(r / d));
}

// A model of four bodies in zero gravity: every strap type with its ends on different bodies,
// in general 3D positions, for the force and virtual work checks.
std::string forceModel() {
    return body("A", "0.1 -0.2 0.05", "0.9 0.1 -0.2 0.3") +
           body("B", "0.4 0.3 0.2", "0.8 -0.3 0.1 0.2") +
           body("C", "-0.1 0.05 -0.02", "0.7 0.2 0.4 -0.1") + body("D", "0.05 0.4 0.3") +
           R"(
<MUSCLE ID="Line" Strap="TwoPoint" OriginBodyID="A" Origin="-0.2 -0.1 0.1" InsertionBodyID="B"
 Insertion="0.3 0.25 0.3")" +
           muscleParameters + R"(/>
<MUSCLE ID="Pulleys" Strap="NPoint" OriginBodyID="A" Origin="-0.2 -0.1 0.1" ViaPoint0BodyID="C"
 ViaPoint0="0.05 0.1 0.2" ViaPoint1BodyID="D" ViaPoint1="0.1 0.3 0.05" InsertionBodyID="B"
 Insertion="0.3 0.25 0.3")" +
           muscleParameters + R"(/>
<MUSCLE ID="Wrap" Strap="CylinderWrap" OriginBodyID="A" Origin="-0.25 -0.05 -0.08"
 InsertionBodyID="B" Insertion="0.25 -0.03 0.12" CylinderBodyID="C" CylinderPosition="0 0.02 0"
 CylinderRadius="0.08" CylinderAxis="0.1 -0.15 1")" +
           muscleParameters + R"(/>
<MUSCLE ID="Wrap2" Strap="TwoCylinderWrap" OriginBodyID="A" Origin="-0.3 0.02 -0.08"
 InsertionBodyID="B" Insertion="0.32 0.01 0.12" CylinderBodyID="C" Cylinder1Position="-0.1 0.02 0"
 Cylinder1Radius="0.05" Cylinder2Position="0.12 0.01 0.02" Cylinder2Radius="-0.04"
 CylinderAxis="0.1 -0.15 1")" +
           muscleParameters + R"(/>
)";
}

} // namespace

class TestStraps : public QObject {
    Q_OBJECT

private slots:
    void pointStrapLengthsArePolylineLengths() {
        auto sim =
            loadWithoutGravity(body("A", "0 0 0") + body("B", "3 4 0") + body("C", "3 4 12") + R"(
<MUSCLE ID="Two" Strap="TwoPoint" OriginBodyID="A" Origin="0 0 0" InsertionBodyID="C"
 Insertion="3 4 12")" + muscleParameters +
                               R"(/>
<MUSCLE ID="Three" Strap="ThreePoint" OriginBodyID="A" Origin="0 0 0" MidPointBodyID="B"
 MidPoint="3 4 0" InsertionBodyID="C" Insertion="3 4 12")" +
                               muscleParameters + R"(/>
<MUSCLE ID="Many" Strap="NPoint" OriginBodyID="A" Origin="0 0 0" ViaPoint0BodyID="World"
 ViaPoint0="3 0 0" ViaPointBody1="B" ViaPoint1="3 4 0" ViaPoint2BodyID="C" ViaPoint2="3 4 12"
 InsertionBodyID="A" Insertion="0 0 12")" +
                               muscleParameters + R"(/>
)");
        QVERIFY(sim);
        Strap &two = strapOf(*sim, "Two"), &three = strapOf(*sim, "Three"),
              &many = strapOf(*sim, "Many");
        // 5-12-13 and 3-4-5 triangles: 13; 5 + 12; 3 + 4 + 12 + 5.
        QCOMPARE(two.length(), 13.0);
        QCOMPARE(three.length(), 17.0);
        QCOMPARE(many.length(), 24.0);
        QCOMPARE(many.path().size(), size_t(5));

        // Moved bodies: still the polyline through the attachments where they now are.
        rotateBody(bodyOf(*sim, "C"), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), M_PI / 2);
        rotateBody(bodyOf(*sim, "B"), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -2, 0.5), 0.7);
        for (Strap *s : {&two, &three, &many})
            s->calculate(0);
        // C's point (3, 4, 12) turned a quarter about Z is (−4, 3, 12).
        QVERIFY(std::abs(two.length() - std::sqrt(16.0 + 9.0 + 144.0)) < 1e-12);
        const Eigen::Vector3d b = bodyOf(*sim, "B").pointToWorld(Eigen::Vector3d::Zero());
        const Eigen::Vector3d c(-4, 3, 12);
        QVERIFY(std::abs(three.length() - (b.norm() + (c - b).norm())) < 1e-12);
        QVERIFY(std::abs(many.length() -
                         polylineLength({Eigen::Vector3d::Zero(), Eigen::Vector3d(3, 0, 0), b, c,
                                         Eigen::Vector3d(0, 0, 12)})) < 1e-12);
        for (Strap *s : {&two, &three, &many})
            QVERIFY(std::abs(s->length() - polylineLength(s->path())) < 1e-12);
    }

    void cylinderWrapIsTangentsPlusArcOrTheStraightLine() {
        const double a = 0.3, b = 0.05, r = 0.1;
        auto sim = loadWithoutGravity(body("Cylinder", "0 0 0") + R"(
<MUSCLE ID="Under" Strap="CylinderWrap" OriginBodyID="World" Origin="-0.3 -0.05 0"
 InsertionBodyID="World" Insertion="0.3 -0.05 0" CylinderBodyID="Cylinder"
 CylinderPosition="0 0 0" CylinderRadius="0.1" CylinderAxis="0 0 1")" +
                                      muscleParameters + R"(/>
<MUSCLE ID="Over" Strap="CylinderWrap" OriginBodyID="World" Origin="-0.3 0.05 -0.1"
 InsertionBodyID="World" Insertion="0.3 0.05 0.2" CylinderBodyID="Cylinder"
 CylinderPosition="0 0 0" CylinderRadius="-0.1" CylinderAxis="0 0 1")" +
                                      muscleParameters + R"(/>
<MUSCLE ID="Clear" Strap="CylinderWrap" OriginBodyID="World" Origin="-0.3 -0.15 0"
 InsertionBodyID="World" Insertion="0.3 -0.15 0" CylinderBodyID="Cylinder"
 CylinderPosition="0 0 0" CylinderRadius="0.1" CylinderAxis="0 0 1")" +
                                      muscleParameters + R"(/>
)");
        QVERIFY(sim);
        auto &under = static_cast<CylinderWrapStrap &>(strapOf(*sim, "Under"));
        auto &over = static_cast<CylinderWrapStrap &>(strapOf(*sim, "Over"));
        auto &clear = static_cast<CylinderWrapStrap &>(strapOf(*sim, "Clear"));
        // d = √(0.09 + 0.0025), tangents √(d² − r²) = √0.0825 = 0.287228 each, and the arc
        // π − 2 atan(1/6) − 2 acos(0.1 / d) = π − 0.330297 − 2.471532 = 0.339764 rad, so the
        // length is 2 × 0.287228 + 0.1 × 0.339764 = 0.608433.
        const double planar = symmetricWrapPlanarLength(a, b, r);
        QVERIFY(std::abs(planar - 0.608433) < 1e-6);
        QVERIFY(under.wrapping());
        QVERIFY2(std::abs(under.length() - planar) < 1e-12,
                 qPrintable(QString::number(under.length())));
        // Mirrored above the axis with a negative radius, and rising 0.3 along the axis: the
        // unrolled path is the hypotenuse.
        QVERIFY(over.wrapping());
        QVERIFY(std::abs(over.length() - std::hypot(planar, 0.3)) < 1e-12);
        // The path passes below the cylinder: the straight line.
        QVERIFY(!clear.wrapping());
        QCOMPARE(clear.length(), 0.6);
        // The drawn path lies on or outside the cylinder.
        for (const auto &p : under.path())
            QVERIFY(std::hypot(p.x(), p.y()) > r - 1e-12);

        // Exactly half a turn: from (0.3, r) along y = r, round the far side, back along
        // y = −r. The tangent points (0, ±r) are opposite (their cross product is −0), which
        // is the 180° limit itself and still wraps: 0.3 + π r + 0.3.
        CylinderWrapStrap::Wrap half;
        QVERIFY(CylinderWrapStrap::wrap({0.3, r, 0}, {0.3, -r, 0}, r, half));
        QCOMPARE(half.arc, M_PI);
        QVERIFY(std::abs(half.length - (0.6 + M_PI * r)) < 1e-15);
        QVERIFY((half.t1 - Eigen::Vector3d(0, r, 0)).norm() < 1e-15);
        QVERIFY((half.t2 - Eigen::Vector3d(0, -r, 0)).norm() < 1e-15);
        QVERIFY((half.originDirection - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-15);
        QVERIFY((half.insertionDirection - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-15);
        // With the insertion 1 mm higher its tangent point moves on past (0, −r): the arc
        // would be a little over 180°, so there is no wrap and the path is the straight line.
        QVERIFY(CylinderWrapStrap::wrap({0.3, r, 0}, {0.3, -r + 1e-3, 0}, r, half) && half.arc == 0);
    }

    void cylinderWrapEngagesAndReleasesAsTheHingeTurns() {
        // An arm on a hinge about Z at the origin, with the cylinder round the hinge on the fixed
        // base. The insertion is 0.3 m out along the arm, 0.02 m below it; the origin is on the
        // base at (−0.3, −0.02). The arm turns at 1 rad/s (no gravity, no tension: the muscle's
        // Fixed driver gives activation 0, so its strap is updated every step).
        const double r = 0.05, omega = 1.0;
        auto sim =
            loadWithoutGravity(body("Base", "0 0 0") + body("Arm", "0.15 0 0", "1 0 0 0") + R"(
<JOINT ID="Weld" Type="Fixed" Body1ID="Base" Body2ID="World"/>
<JOINT ID="Elbow" Type="Hinge" Body1ID="Arm" Body2ID="Base" HingeAnchor="World 0 0 0"
 HingeAxis="World 0 0 1"/>
<MUSCLE ID="Flexor" Strap="CylinderWrap" OriginBodyID="Base" Origin="-0.3 -0.02 0"
 InsertionBodyID="Arm" Insertion="0.3 -0.02 0" CylinderBodyID="Base" CylinderPosition="0 0 0"
 CylinderRadius="0.05" CylinderAxis="0 0 1")" +
                               muscleParameters + R"(/>
<DRIVER ID="Off" Type="Fixed" Target="Flexor" Value="0"/>
)");
        QVERIFY(sim);
        Body &arm = bodyOf(*sim, "Arm");
        auto &strap = static_cast<CylinderWrapStrap &>(strapOf(*sim, "Flexor"));
        const Eigen::Vector3d o(-0.3, -0.02, 0), iLocal(0.15, -0.02, 0);
        // The straight line misses the cylinder when its distance from the axis exceeds r with
        // the axis above it (the anticlockwise wrap runs underneath).
        auto lineClears = [&](const Eigen::Vector3d &i) {
            const Eigen::Vector3d u = (i - o).normalized();
            return u.cross(-o).z() > r; // the axis to the left of the line, beyond r
        };
        // Start turned −0.3 rad (clear, below), turn up to +0.3 rad, then back to −0.3 rad.
        rotateBody(arm, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), -0.3);
        auto spin = [&](double w) {
            const Eigen::Vector3d v = Eigen::Vector3d(0, 0, w).cross(arm.position());
            dBodySetAngularVel(arm.odeBody(), 0, 0, w);
            dBodySetLinearVel(arm.odeBody(), v.x(), v.y(), v.z());
        };
        spin(omega);
        int engaged = 0, released = 0, mismatches = 0;
        bool wasWrapping = false;
        double worstLength = 0, previousLength = -1, biggestJump = 0;
        for (int step = 0; step < 12000; ++step) {
            if (step == 6000)
                spin(-omega);
            const Eigen::Vector3d i = arm.pointToWorld(iLocal);
            sim->step();
            // The strap was computed at the pose before the step.
            const bool clears = lineClears(i);
            if (strap.wrapping() == clears)
                ++mismatches;
            if (strap.wrapping() && !wasWrapping)
                ++engaged;
            if (!strap.wrapping() && wasWrapping)
                ++released;
            wasWrapping = strap.wrapping();
            // Straight or tangents plus arc, computed from the end points alone.
            double expected = (i - o).norm();
            if (!clears) {
                const double d1 = o.head<2>().norm(), d2 = i.head<2>().norm();
                const double a1 = std::atan2(o.y(), o.x()) + std::acos(r / d1);
                const double a2 = std::atan2(i.y(), i.x()) - std::acos(r / d2);
                double arc = a2 - a1;
                arc -= 2 * M_PI * std::floor(arc / (2 * M_PI));
                expected = std::sqrt(d1 * d1 - r * r) + std::sqrt(d2 * d2 - r * r) + r * arc;
            }
            worstLength = std::max(worstLength, std::abs(strap.length() - expected));
            if (previousLength >= 0)
                biggestJump = std::max(biggestJump, std::abs(strap.length() - previousLength));
            previousLength = strap.length();
        }
        QCOMPARE(engaged, 1);
        QCOMPARE(released, 1);
        // The wrap state agrees with the line test at every step but at most at the two
        // crossings (where the two tests differ only by rounding).
        QVERIFY2(mismatches <= 2, qPrintable(QString::number(mismatches)));
        QVERIFY2(worstLength < 1e-9, qPrintable(QString::number(worstLength)));
        // The length is continuous through engagement and release: no jump beyond one step's
        // motion (|dL/dθ| ≤ 0.3 m per rad, 1e-4 rad per step).
        QVERIFY2(biggestJump < 0.3 * omega * 1e-4 * 1.05, qPrintable(QString::number(biggestJump)));
    }

    void twoCylinderWrapMatchesHandWorkedPaths() {
        // Cylinders of radius 0.05 at x = ∓0.1, the ends 0.1 beyond them on the X axis.
        // Both positive: under both, along the common bottom tangent. Each end tangent is
        // √(0.1² − 0.05²) and meets its cylinder at acos(0.5) = π/3 from the X axis, so each
        // arc is π/2 − π/3 = π/6; the bridge is 0.2.
        // Opposite signs: under the first, over the second, crossing between them at the
        // midpoint at asin(0.05 / 0.1) = π/6 to the X axis: each arc is π/2 + π/6 − π/3 = π/3,
        // the bridge 2 √(0.1² − 0.05²).
        const double r = 0.05, tangent = std::sqrt(0.01 - 0.0025);
        const double bothUnder = 2 * tangent + 2 * r * M_PI / 6 + 0.2;
        const double crossing = 2 * tangent + 2 * r * M_PI / 3 + 2 * tangent;
        const std::string ends = R"( OriginBodyID="World" Origin="-0.2 0 0" InsertionBodyID="World"
 Insertion="0.2 0 0" CylinderBodyID="Cylinders" CylinderAxis="0 0 1")";
        const std::string risingEnds = R"( OriginBodyID="World" Origin="-0.2 0 -0.1"
 InsertionBodyID="World" Insertion="0.2 0 0.1" CylinderBodyID="Cylinders" CylinderAxis="0 0 1")";
        auto sim = loadWithoutGravity(body("Cylinders", "0 0 0") + R"(
<MUSCLE ID="BothUnder" Strap="TwoCylinderWrap")" +
                                      ends + R"( Cylinder1Position="-0.1 0 0"
 Cylinder1Radius="0.05" Cylinder2Position="0.1 0 0" Cylinder2Radius="0.05")" +
                                      muscleParameters + R"(/>
<MUSCLE ID="Crossing" Strap="TwoCylinderWrap")" +
                                      ends + R"( Cylinder1Position="-0.1 0 0"
 Cylinder1Radius="0.05" Cylinder2Position="0.1 0 0" Cylinder2Radius="-0.05")" +
                                      muscleParameters + R"(/>
<MUSCLE ID="Rising" Strap="TwoCylinderWrap")" +
                                      risingEnds + R"( Cylinder1Position="-0.1 0 0"
 Cylinder1Radius="0.05" Cylinder2Position="0.1 0 0" Cylinder2Radius="0.05")" +
                                      muscleParameters + R"(/>
<MUSCLE ID="FirstOnly" Strap="TwoCylinderWrap")" +
                                      ends + R"( Cylinder1Position="-0.1 0 0"
 Cylinder1Radius="0.05" Cylinder2Position="0.1 0.3 0" Cylinder2Radius="0.05")" +
                                      muscleParameters + R"(/>
<MUSCLE ID="FirstOnlySingle" Strap="CylinderWrap")" +
                                      ends + R"( CylinderPosition="-0.1 0 0"
 CylinderRadius="0.05")" + muscleParameters +
                                      R"(/>
<MUSCLE ID="SecondOnly" Strap="TwoCylinderWrap")" +
                                      ends + R"( Cylinder1Position="-0.1 0.3 0"
 Cylinder1Radius="0.05" Cylinder2Position="0.1 0 0" Cylinder2Radius="0.05")" +
                                      muscleParameters + R"(/>
<MUSCLE ID="Neither" Strap="TwoCylinderWrap")" +
                                      ends + R"( Cylinder1Position="-0.1 -0.06 0"
 Cylinder1Radius="-0.05" Cylinder2Position="0.1 0.3 0" Cylinder2Radius="0.05")" +
                                      muscleParameters + R"(/>
)");
        QVERIFY(sim);
        using Wrap = TwoCylinderWrapStrap::Wrap;
        auto strap = [&](const char *id) -> TwoCylinderWrapStrap & {
            return static_cast<TwoCylinderWrapStrap &>(strapOf(*sim, id));
        };
        auto near = [](double a, double b) { return std::abs(a - b) < 1e-12; };
        QCOMPARE(strap("BothUnder").wrap(), Wrap::Both);
        QVERIFY2(near(strap("BothUnder").length(), bothUnder),
                 qPrintable(QString::number(strap("BothUnder").length(), 'g', 17)));
        QCOMPARE(strap("Crossing").wrap(), Wrap::Both);
        QVERIFY2(near(strap("Crossing").length(), crossing),
                 qPrintable(QString::number(strap("Crossing").length(), 'g', 17)));
        // Rising 0.2 along the axes: the unrolled path is the hypotenuse.
        QCOMPARE(strap("Rising").wrap(), Wrap::Both);
        QVERIFY(near(strap("Rising").length(), std::hypot(bothUnder, 0.2)));
        // The tangent points of the rising path climb at the constant slope: the first lies
        // 'tangent' along the unrolled path from the origin, at z = −0.1 + 0.2 tangent / P.
        const auto &fp = strap("Rising").forcePoints();
        QVERIFY(std::abs(fp[2].point.z() - (-0.1 + 0.2 * tangent / bothUnder)) < 1e-12);
        QVERIFY(std::abs(fp[5].point.z() - (0.1 - 0.2 * tangent / bothUnder)) < 1e-12);

        // With the second cylinder well above the path, only the first is wrapped: the same as
        // the single-cylinder wrap, two tangents √0.0075 and √0.0875 and the arc between.
        const double d2 = 0.3;
        const double single =
            tangent + std::sqrt(d2 * d2 - r * r) + r * (M_PI - M_PI / 3 - std::acos(r / d2));
        QCOMPARE(strap("FirstOnly").wrap(), Wrap::Cylinder1);
        QVERIFY(near(strap("FirstOnly").length(), single));
        QVERIFY(near(strapOf(*sim, "FirstOnlySingle").length(), single));
        QCOMPARE(strap("SecondOnly").wrap(), Wrap::Cylinder2);
        QVERIFY(near(strap("SecondOnly").length(), single));
        // The first cylinder's wrap would run over it, on the side the path clears; the
        // second is far above: the straight line.
        QCOMPARE(strap("Neither").wrap(), Wrap::Straight);
        QCOMPARE(strap("Neither").length(), 0.4);
        for (const char *id : {"BothUnder", "Crossing", "FirstOnly", "SecondOnly"})
            QVERIFY(std::abs(polylineLength(strap(id).path()) - strap(id).length()) < 1e-3);
    }

    void twoCylinderWrapHandsOverBetweenCylindersContinuously() {
        // The insertion body swings about Z round the second cylinder's axis, from above it to
        // below, so that the path goes from wrapping both cylinders to wrapping the first alone:
        // the length is continuous throughout and both states occur.
        auto sim = loadWithoutGravity(body("Cylinders", "0 0 0") + body("Arm", "0.25 0 0") + R"(
<MUSCLE ID="M" Strap="TwoCylinderWrap" OriginBodyID="World" Origin="-0.2 0 0"
 InsertionBodyID="Arm" Insertion="0.3 0 0.05" CylinderBodyID="Cylinders"
 Cylinder1Position="-0.1 0 0" Cylinder1Radius="0.05" Cylinder2Position="0.1 0 0"
 Cylinder2Radius="0.05" CylinderAxis="0 0 1")" +
                                      muscleParameters + R"(/>
)");
        QVERIFY(sim);
        auto &strap = static_cast<TwoCylinderWrapStrap &>(strapOf(*sim, "M"));
        Body &arm = bodyOf(*sim, "Arm");
        using Wrap = TwoCylinderWrapStrap::Wrap;
        const double step = 1e-4;
        rotateBody(arm, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::UnitZ(), 0.8);
        strap.calculate(0);
        double previous = strap.length(), biggestJump = 0;
        bool sawOne = strap.wrap() == Wrap::Cylinder1, sawBoth = strap.wrap() == Wrap::Both;
        for (int k = 0; k < 16000; ++k) {
            rotateBody(arm, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::UnitZ(), -step);
            strap.calculate(0);
            QVERIFY(strap.wrap() != Wrap::Inside);
            sawOne = sawOne || strap.wrap() == Wrap::Cylinder1;
            sawBoth = sawBoth || strap.wrap() == Wrap::Both;
            biggestJump = std::max(biggestJump, std::abs(strap.length() - previous));
            previous = strap.length();
        }
        QVERIFY(sawOne);
        QVERIFY(sawBoth);
        // The insertion is 0.2 from the pivot: it moves 0.2 × 1e-4 per step at most.
        QVERIFY2(biggestJump < 0.2 * step * 1.01, qPrintable(QString::number(biggestJump)));
    }

    void forcesSumToZeroAndDoTheVirtualWork() {
        auto sim = loadWithoutGravity(forceModel());
        QVERIFY(sim);
        const Eigen::Vector3d pivot(0.2, -0.3, 0.4);
        const std::vector<Eigen::Vector3d> axes = {Eigen::Vector3d(1, 0.2, -0.3),
                                                   Eigen::Vector3d(-0.1, 1, 0.4),
                                                   Eigen::Vector3d(0.3, -0.2, 1)};
        for (const char *id : {"Line", "Pulleys", "Wrap", "Wrap2"}) {
            Strap &strap = strapOf(*sim, id);
            strap.calculate(0);
            QVERIFY2(totalDirection(strap).norm() < 1e-12, id);
            if (std::string(id) == "Wrap")
                QVERIFY(static_cast<CylinderWrapStrap &>(strap).wrapping());
            if (std::string(id) == "Wrap2")
                QCOMPARE(static_cast<TwoCylinderWrapStrap &>(strap).wrap(),
                         TwoCylinderWrapStrap::Wrap::Both);
            for (Body *b : strap.bodies()) {
                for (const auto &axis : axes) {
                    const VirtualWork w = virtualWork(strap, *b, pivot, axis);
                    QVERIFY2(w.agrees(),
                             qPrintable(QString(id) + " " + b->id().c_str() + ": " + w.text()));
                }
            }
        }
    }

    void cylinderWrapReactionDoesVirtualWorkForTurnsOfItsBody() {
        // With wrap-reaction the cylinder's body takes the rope's pull at the tangent points.
        auto sim = loadWithoutGravity(forceModel(), "wrap-reaction");
        QVERIFY(sim);
        Strap &strap = strapOf(*sim, "Wrap");
        Body &cylinder = bodyOf(*sim, "C");
        QCOMPARE(strap.forcePoints().size(), size_t(4));
        const Eigen::Vector3d axis = Eigen::Vector3d(0.1, -0.15, 1).normalized();
        const Eigen::Vector3d onAxis(0, 0.02, 0);
        for (const auto &pivot : {Eigen::Vector3d(0.2, -0.3, 0.4), Eigen::Vector3d(-0.4, 0.1, 0)}) {
            const VirtualWork w = virtualWork(strap, cylinder, pivot, axis);
            QVERIFY2(w.agrees(), qPrintable(w.text()));
        }
        // A turn across the axis: the rope's reaction has a moment about the axis point of
        // T 2 r sin ψ (sin α − α cos α) (the path climbing at ψ over the arc 2α) that a single
        // force on the axis would lack.
        for (const auto &across : {Eigen::Vector3d(axis.cross(Eigen::Vector3d::UnitX())),
                                   Eigen::Vector3d(axis.cross(Eigen::Vector3d::UnitY()))}) {
            const VirtualWork w = virtualWork(strap, cylinder, onAxis, across);
            QVERIFY2(w.agrees(), qPrintable(w.text()));
        }
    }

    void cylinderWrapReactionIsOneForceOnTheAxisAsGaitSym2014Applied() {
        // GaitSym 2014 (the default): one force −T(u_origin + u_insertion) on the axis at the
        // middle of the two tangent points' heights. It is the sum of the tangent-point forces
        // (so turns about lines along the axis do the same virtual work), and it misses their
        // moment about that axis point, D = Σ (t_k − P) × d_k, for turns across the axis, so
        // the length change there differs from the moment's prediction by exactly −across · D.
        auto gaitsym2014 = loadWithoutGravity(forceModel());
        auto corrected = loadWithoutGravity(forceModel(), "wrap-reaction");
        QVERIFY(gaitsym2014 && corrected);
        Strap &strap = strapOf(*gaitsym2014, "Wrap");
        Strap &exact = strapOf(*corrected, "Wrap");
        Body &cylinder = bodyOf(*gaitsym2014, "C");
        strap.calculate(0);
        exact.calculate(0);
        QCOMPARE(strap.forcePoints().size(), size_t(3));
        QVERIFY(static_cast<CylinderWrapStrap &>(strap).wrapping());
        QVERIFY2(std::abs(strap.length() - exact.length()) < 1e-12,
                 qPrintable(QString::number(strap.length() - exact.length())));
        const StrapForcePoint &p = strap.forcePoints()[2];
        const StrapForcePoint &t1 = exact.forcePoints()[2], &t2 = exact.forcePoints()[3];
        QCOMPARE(p.body, &cylinder);
        QVERIFY((p.direction - (t1.direction + t2.direction)).norm() < 1e-12);
        // On the axis (given in world coordinates), at the middle height of the tangent points.
        const Eigen::Vector3d axis = Eigen::Vector3d(0.1, -0.15, 1).normalized();
        const Eigen::Vector3d centre(0, 0.02, 0);
        const Eigen::Vector3d offset = p.point - centre;
        QVERIFY2((offset - offset.dot(axis) * axis).norm() < 1e-12,
                 qPrintable(QString::number((offset - offset.dot(axis) * axis).norm())));
        QVERIFY(std::abs(offset.dot(axis) -
                         0.5 * ((t1.point - centre).dot(axis) + (t2.point - centre).dot(axis))) <
                1e-12);
        for (const auto &pivot : {Eigen::Vector3d(0.2, -0.3, 0.4), Eigen::Vector3d(-0.4, 0.1, 0)}) {
            const VirtualWork w = virtualWork(strap, cylinder, pivot, axis);
            QVERIFY2(w.agrees(), qPrintable(w.text()));
        }
        const Eigen::Vector3d missing =
            (t1.point - p.point).cross(t1.direction) + (t2.point - p.point).cross(t2.direction);
        for (const auto &across : {Eigen::Vector3d(axis.cross(Eigen::Vector3d::UnitX())),
                                   Eigen::Vector3d(axis.cross(Eigen::Vector3d::UnitY()))}) {
            const Eigen::Vector3d a = across.normalized();
            const VirtualWork w = virtualWork(strap, cylinder, p.point, a);
            const double gap = w.measured - w.predicted;
            QVERIFY2(std::abs(gap + a.dot(missing)) < 1e-6,
                     qPrintable(QString("%1 %2").arg(gap).arg(-a.dot(missing))));
            QVERIFY2(std::abs(gap) > 0.02 * std::abs(w.measured), qPrintable(w.text()));
        }
    }
};

GAITSYM_REGISTER_TEST(TestStraps)
#include "tst_straps.moc"
