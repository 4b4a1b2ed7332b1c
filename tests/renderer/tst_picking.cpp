// Picking tests: the ray through a pixel, Möller–Trumbore against triangles worked by hand, and
// the nearest body of a scene in its own frame, on its mesh or its placeholder box.
#include "Picking.h"

#include <QTest>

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
