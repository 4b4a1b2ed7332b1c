// SPDX-License-Identifier: GPL-3.0-or-later
// Picking tests: the ray through a pixel, Möller–Trumbore against triangles worked by hand, and
// the nearest body of a scene in its own frame, on its mesh or its placeholder box; spheres,
// capsules and a ray's closest approach to a segment by hand, and the nearest element (body,
// geom, muscle, marker) of a scene as the style draws it.
#include "Picking.h"

#include <QTest>

namespace gaitsym::render {
// Test output of element keys.
inline char *toString(const ElementKey &key)
{
    return QTest::toString(QString("%1 %2").arg(int(key.kind)).arg(QString::fromStdString(key.id)));
}
} // namespace gaitsym::render

#include <cmath>
#include <numbers>

using namespace gaitsym;
using namespace gaitsym::render;

namespace {

// A box [-sx/2, sx/2] × … as 12 triangles, anticlockwise from outside.
std::shared_ptr<scene::Mesh> boxMesh(const Eigen::Vector3d &size)
{
    auto mesh = std::make_shared<scene::Mesh>();
    for (int i = 0; i < 8; ++i)
        mesh->vertices.push_back(Eigen::Vector3f(float((i & 1 ? 0.5 : -0.5) * size.x()),
                                                 float((i & 2 ? 0.5 : -0.5) * size.y()),
                                                 float((i & 4 ? 0.5 : -0.5) * size.z())));
    const std::uint32_t faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                                       {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
    for (const auto &q : faces) {
        mesh->triangles.push_back({q[0], q[1], q[2]});
        mesh->triangles.push_back({q[0], q[2], q[3]});
    }
    for (const auto &v : mesh->vertices)
        mesh->bounds.extend(v.cast<double>());
    return mesh;
}

Ray ray(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction)
{
    Ray r;
    r.origin = origin;
    r.direction = direction.normalized();
    return r;
}

} // namespace

class TestPicking : public QObject {
    Q_OBJECT

private slots:
    // The triangle (0,0,0), (1,0,0), (0,1,0) and rays along −Z: a hit at (0.25, 0.25) one
    // metre down; misses outside the triangle, behind the origin, beyond the length, and along
    // the triangle's plane.
    void rayMeetsTriangleWhereWorkedByHand()
    {
        const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
        auto t = intersectTriangle(ray({0.25, 0.25, 1}, {0, 0, -1}), a, b, c);
        QVERIFY(t);
        QCOMPARE(*t, 1.0);
        // From below, the back face: met as well.
        t = intersectTriangle(ray({0.25, 0.25, -2}, {0, 0, 1}), a, b, c);
        QVERIFY(t && std::abs(*t - 2) < 1e-15);
        // Slanted: from (1, 1, 1) towards (0.2, 0.3, 0): t = |(0.8, 0.7, 1)|.
        t = intersectTriangle(ray({1, 1, 1}, {-0.8, -0.7, -1}), a, b, c);
        QVERIFY(t && std::abs(*t - std::sqrt(0.64 + 0.49 + 1)) < 1e-12);
        QVERIFY(!intersectTriangle(ray({0.75, 0.75, 1}, {0, 0, -1}), a, b, c));  // u + v > 1
        QVERIFY(!intersectTriangle(ray({-0.1, 0.5, 1}, {0, 0, -1}), a, b, c));   // u < 0
        QVERIFY(!intersectTriangle(ray({0.25, 0.25, -1}, {0, 0, -1}), a, b, c)); // behind
        QVERIFY(!intersectTriangle(ray({-1, 0.25, 0}, {1, 0, 0}), a, b, c));     // in its plane
        Ray shortRay = ray({0.25, 0.25, 1}, {0, 0, -1});
        shortRay.length = 0.9;
        QVERIFY(!intersectTriangle(shortRay, a, b, c));
    }

    // A 0.2 × 0.4 × 0.6 box: from −X the near face at x = −0.1, from inside the far one.
    void rayMeetsTheNearestFaceOfAMeshAndABox()
    {
        const Eigen::Vector3d size(0.2, 0.4, 0.6);
        const auto mesh = boxMesh(size);
        const Ray outside = ray({-2, 0.1, 0.2}, {1, 0, 0});
        auto t = intersectMesh(outside, *mesh);
        QVERIFY(t && std::abs(*t - 1.9) < 1e-7);
        t = intersectBox(outside, size);
        QVERIFY(t && std::abs(*t - 1.9) < 1e-15);
        const Ray inside = ray({0, 0, 0}, {0, 0, 1});
        t = intersectBox(inside, size);
        QVERIFY(t && std::abs(*t - 0.3) < 1e-15);
        QVERIFY(!intersectMesh(ray({-2, 0.3, 0}, {1, 0, 0}), *mesh));
        QVERIFY(!intersectBox(ray({-2, 0.3, 0}, {1, 0, 0}), size));
        QVERIFY(!intersectBox(ray({-2, 0, 0}, {-1, 0, 0}), size));
    }

    // Body A at (1, 2, 3) turned 90° about Z (its X along world Y) with the 0.2 × 0.4 × 0.6 box
    // mesh; body B further along without a mesh. A ray from (1, 0, 3.1) along +Y meets A's
    // face at local x = −0.1, world y = 1.9: local (−0.1, 0, 0.1).
    void pickFindsTheNearestBodyInItsFrame()
    {
        scene::Scene s;
        scene::Body a;
        a.id = "A";
        a.pose.position = {1, 2, 3};
        a.pose.orientation = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
        a.mesh = boxMesh({0.2, 0.4, 0.6});
        a.placeholderSize = {0.3, 0.3, 0.3};
        scene::Body b;
        b.id = "B";
        b.pose.position = {1, 5, 3};
        b.placeholderSize = {1, 1, 1};
        s.bodies = {b, a};
        RenderStyle style;
        const Ray r = ray({1, 0, 3.1}, {0, 1, 0});
        auto pick = pickBody(s, r, style);
        QVERIFY(pick);
        QCOMPARE(pick->bodyId, std::string("A"));
        QCOMPARE(pick->bodyIndex, size_t(1));
        QVERIFY(std::abs(pick->distance - 1.9) < 1e-7);
        QVERIFY((pick->world - Eigen::Vector3d(1, 1.9, 3.1)).norm() < 1e-7);
        QVERIFY((pick->local - Eigen::Vector3d(-0.1, 0, 0.1)).norm() < 1e-7);
        // Meshes hidden: A's placeholder box, 0.15 from its centre.
        style.showMeshes = false;
        pick = pickBody(s, r, style);
        QVERIFY(pick && pick->bodyId == "A");
        QVERIFY((pick->world - Eigen::Vector3d(1, 1.85, 3.1)).norm() < 1e-12);
        // Past A: B's box (no mesh), face at y = 4.5.
        pick = pickBody(s, ray({1.4, 0, 3}, {0, 1, 0}), style);
        QVERIFY(pick && pick->bodyId == "B");
        QVERIFY(std::abs(pick->world.y() - 4.5) < 1e-12);
        QVERIFY(!pickBody(s, ray({1, 0, 10}, {0, 1, 0}), style));
        style.showBodies = false;
        QVERIFY(!pickBody(s, r, style));
    }

    // A unit sphere at the origin from (−3, 0.6, 0) along +X: met at x = −0.8, t = 2.2; from
    // inside, where it leaves. A capsule of radius 0.5 around (0, 0, 0)–(0, 0, 2): its side at
    // x = −0.5, its top cap at z = 2.5, and the rim of a cap at z = 2.3 where x² = 0.25 − 0.09.
    void sphereAndCapsuleAreMetWhereWorkedByHand()
    {
        const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        auto t = intersectSphere(ray({-3, 0.6, 0}, {1, 0, 0}), centre, 1);
        QVERIFY(t && std::abs(*t - 2.2) < 1e-12);
        t = intersectSphere(ray({0, 0, 0}, {0, 1, 0}), centre, 1);
        QVERIFY(t && std::abs(*t - 1) < 1e-12);
        QVERIFY(!intersectSphere(ray({-3, 1.01, 0}, {1, 0, 0}), centre, 1));
        QVERIFY(!intersectSphere(ray({3, 0, 0}, {1, 0, 0}), centre, 1)); // behind
        const Eigen::Vector3d a(0, 0, 0), b(0, 0, 2);
        t = intersectCapsule(ray({-2, 0, 1}, {1, 0, 0}), a, b, 0.5);
        QVERIFY(t && std::abs(*t - 1.5) < 1e-12);
        t = intersectCapsule(ray({0, 0, 5}, {0, 0, -1}), a, b, 0.5);
        QVERIFY(t && std::abs(*t - 2.5) < 1e-12);
        t = intersectCapsule(ray({-2, 0, 2.3}, {1, 0, 0}), a, b, 0.5);
        QVERIFY(t && std::abs(*t - 1.6) < 1e-12);
        QVERIFY(!intersectCapsule(ray({-2, 0, 2.6}, {1, 0, 0}), a, b, 0.5));
        QVERIFY(!intersectCapsule(ray({-2, 0.6, 1}, {1, 0, 0}), a, b, 0.5));
    }

    // The ray from the origin along +X against segments: one across it at x = 2, one behind it
    // (the ray's start is nearest), one parallel to it, one beyond the ray's length.
    void closestApproachOfARayAndASegment()
    {
        const Ray r = ray({0, 0, 0}, {1, 0, 0});
        Approach a = closestApproach(r, {2, 1, -1}, {2, 1, 1});
        QVERIFY(std::abs(a.t - 2) < 1e-12 && std::abs(a.s - 0.5) < 1e-12);
        QVERIFY(std::abs(a.gap - 1) < 1e-12);
        a = closestApproach(r, {-3, 2, 0}, {-1, 2, 0});
        QCOMPARE(a.t, 0.0);
        QCOMPARE(a.s, 1.0);
        QVERIFY(std::abs(a.gap - std::sqrt(5.0)) < 1e-12);
        a = closestApproach(r, {1, 1, 0}, {3, 1, 0});
        QVERIFY(std::abs(a.gap - 1) < 1e-12);
        Ray shortRay = r;
        shortRay.length = 1;
        a = closestApproach(shortRay, {4, 0, -1}, {4, 0, 1});
        QCOMPARE(a.t, 1.0);
        QVERIFY(std::abs(a.gap - 3) < 1e-12);
        // A segment that is a point.
        a = closestApproach(r, {2, 0, 0.3}, {2, 0, 0.3});
        QVERIFY(std::abs(a.t - 2) < 1e-12 && std::abs(a.gap - 0.3) < 1e-12);
    }

    // Rays along +X at height 0.5 from x = −5. Muscle Near runs up x = 0 at y = 0.004, inside
    // its 5 mm radius; Far runs up x = 1 on the ray. The ray 12 mm to the side misses Near (8 mm
    // away) until the slack (1 mm per metre, 5 mm at Near) takes it in.
    void pickElementFindsTheNearestMuscle()
    {
        scene::Scene s;
        scene::Muscle nearMuscle, farMuscle;
        nearMuscle.id = "Near";
        nearMuscle.path = {{0, 0.004, 0}, {0, 0.004, 1}, {0.5, 0.004, 1.5}};
        farMuscle.id = "Far";
        farMuscle.path = {{1, 0, 0}, {1, 0, 1}};
        s.muscles = {farMuscle, nearMuscle};
        RenderStyle style;
        QCOMPARE(style.strapRadius, 0.005);
        const Ray r = ray({-5, 0, 0.5}, {1, 0, 0});
        auto pick = pickElement(s, r, style);
        QVERIFY(pick);
        QCOMPARE(pick->element, (ElementKey{ElementKind::Muscle, "Near"}));
        QVERIFY(std::abs(pick->distance - 5) < 1e-12);
        QVERIFY((pick->world - Eigen::Vector3d(0, 0, 0.5)).norm() < 1e-12);
        style.hidden.insert({ElementKind::Muscle, "Near"});
        pick = pickElement(s, r, style);
        QVERIFY(pick && pick->element.id == "Far" && std::abs(pick->distance - 6) < 1e-12);
        style.hidden.clear();
        const Ray aside = ray({-5, 0.012, 0.5}, {1, 0, 0});
        QVERIFY(!pickElement(s, aside, style));
        pick = pickElement(s, aside, style, 0.001);
        QVERIFY(pick && pick->element.id == "Near");
        style.showMuscles = false;
        QVERIFY(!pickElement(s, r, style));
    }

    // Geoms on the ray along +X at height 0.5: capsule Rod (radius 0.05) along Y from y = 0.1 to
    // 0.5 at x = 1, sphere Ball (radius 0.1) at x = 2, box Brick (0.2 wide, turned 45° about Z)
    // at x = 3. The ray at y = 0 passes 0.1 from Rod's end and meets Ball at x = 1.9; at y = 0.2
    // it meets Rod's side at x = 0.95. Ball hidden, Brick's edge at x = 3 − 0.1√2.
    void pickElementFindsTheNearestGeom()
    {
        scene::Scene s;
        scene::Geom rod, ball, brick;
        rod.id = "Rod";
        rod.shape = scene::GeomShape::Capsule;
        rod.pose.position = {1, 0.3, 0.5};
        rod.pose.orientation = Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX());
        rod.radius = 0.05;
        rod.length = 0.4;
        ball.id = "Ball";
        ball.pose.position = {2, 0, 0.5};
        ball.radius = 0.1;
        brick.id = "Brick";
        brick.shape = scene::GeomShape::Box;
        brick.pose.position = {3, 0, 0.5};
        brick.pose.orientation = Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ());
        brick.size = {0.2, 0.2, 0.2};
        s.geoms = {brick, ball, rod};
        RenderStyle style;
        const Ray r = ray({-5, 0, 0.5}, {1, 0, 0});
        auto pick = pickElement(s, r, style);
        QVERIFY(pick);
        QCOMPARE(pick->element, (ElementKey{ElementKind::Geom, "Ball"}));
        QVERIFY(std::abs(pick->distance - 6.9) < 1e-12);
        pick = pickElement(s, ray({-5, 0.2, 0.5}, {1, 0, 0}), style);
        QVERIFY(pick && pick->element.id == "Rod" && std::abs(pick->distance - 5.95) < 1e-12);
        style.hidden.insert({ElementKind::Geom, "Ball"});
        pick = pickElement(s, r, style);
        QVERIFY(pick && pick->element.id == "Brick");
        QVERIFY(std::abs(pick->distance - (8 - 0.1 * std::sqrt(2.0))) < 1e-12);
        style.showGeoms = false;
        QVERIFY(!pickElement(s, r, style));
    }

    // Markers on the ray along +X at height 0.5: reporter Tip at x = 0, MARKER Tip (the same ID,
    // another kind) at x = 1, 3 mm aside, a data target's point at x = 2, and a body's box whose
    // face is at x = 2.75. Each hidden in turn gives the next; a marker inside the box is behind
    // its face.
    void pickElementFindsMarkersByKind()
    {
        scene::Scene s;
        scene::Marker reporter, marker, target, inside;
        reporter.id = "Tip";
        reporter.kind = scene::MarkerKind::Reporter;
        reporter.position = {0, 0, 0.5};
        marker.id = "Tip";
        marker.kind = scene::MarkerKind::Marker;
        marker.position = {1, 0.003, 0.5};
        target.id = "Path";
        target.kind = scene::MarkerKind::DataTargetCurrent;
        target.position = {2, 0, 0.5};
        inside.id = "Inside";
        inside.kind = scene::MarkerKind::Marker;
        inside.position = {3, 0, 0.5};
        s.markers = {inside, target, marker, reporter};
        scene::Body box;
        box.id = "Pelvis";
        box.pose.position = {3, 0, 0.5};
        box.placeholderSize = {0.5, 0.5, 0.5};
        s.bodies = {box};
        RenderStyle style;
        const Ray r = ray({-5, 0, 0.5}, {1, 0, 0});
        const std::pair<ElementKey, double> expected[] = {{{ElementKind::Reporter, "Tip"}, 5},
                                                          {{ElementKind::Marker, "Tip"}, 6},
                                                          {{ElementKind::DataTarget, "Path"}, 7},
                                                          {{ElementKind::Body, "Pelvis"}, 7.75}};
        for (const auto &[key, distance] : expected) {
            const auto pick = pickElement(s, r, style);
            QVERIFY(pick);
            QCOMPARE(pick->element, key);
            QVERIFY(std::abs(pick->distance - distance) < 1e-12);
            style.hidden.insert(key);
        }
        // Everything before it hidden, the box hidden too: the marker inside it.
        auto pick = pickElement(s, r, style);
        QVERIFY(pick && pick->element == (ElementKey{ElementKind::Marker, "Inside"}));
        style.showReporters = false;
        QVERIFY(!pickElement(s, r, style));
        // Shift + click's body pick leaves hidden bodies alone too.
        style.hidden.erase({ElementKind::Body, "Pelvis"});
        QVERIFY(pickBody(s, r, style));
        style.hidden.insert({ElementKind::Body, "Pelvis"});
        QVERIFY(!pickBody(s, r, style));
    }

    // The ray through the pixel where a point projects passes through the point, and starts
    // on the near plane.
    void pixelRayPassesThroughTheProjectedPoint()
    {
        Camera c;
        c.distance = 3;
        c.fieldOfViewDegrees = 30;
        c.azimuthDegrees = 35;
        c.elevationDegrees = 20;
        c.target = {0.5, -0.2, 0.8};
        c.nearClip = 0.1;
        c.farClip = 50;
        const int width = 640, height = 480;
        const Eigen::Vector3d point(0.7, 0.1, 0.6);
        const Eigen::Vector2d pixel = c.project(point, width, height);
        const Ray r = pixelRay(c, pixel.x(), pixel.y(), width, height);
        const Eigen::Vector3d toPoint = point - r.origin;
        QVERIFY((toPoint - toPoint.dot(r.direction) * r.direction).norm() < 1e-9);
        QVERIFY(toPoint.dot(r.direction) > 0);
        const Eigen::Vector3d forward = (c.target - c.eye()).normalized();
        QVERIFY(std::abs((r.origin - c.eye()).dot(forward) - c.nearClip) < 1e-9);
        // The centre of the picture looks at the target.
        const Ray centre = pixelRay(c, width / 2.0, height / 2.0, width, height);
        QVERIFY((centre.direction - forward).norm() < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TestPicking)
#include "tst_picking.moc"
