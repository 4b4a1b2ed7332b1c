// SPDX-License-Identifier: GPL-3.0-or-later
// Scene bounds tests: the world box of bodies (mesh vertices moved by the pose, or placeholder
// boxes) and geoms, against boxes worked out by hand.
#include "Bounds.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace gaitsym;
using namespace gaitsym::render;

namespace {

bool near(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    return (a - b).norm() < 1e-9;
}

Eigen::Quaterniond about(const Eigen::Vector3d &axis, double degrees)
{
    return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180, axis));
}

// Body "A": three vertices (1,0,0), (0,2,0), (0,0,-1) at (10,0,0) turned 90° about Z, so in the
// world (10,1,0), (8,0,0), (10,0,-1). Body "B": no mesh, a 0.2 × 0.4 × 0.6 placeholder at
// (0,0,5). A sphere of radius 0.5 at (0,-3,0); a capsule of length 2 and radius 0.1 at the
// origin with its axis turned onto X (caps at x = ±1).
scene::Scene handWorkedScene()
{
    scene::Scene s;
    auto mesh = std::make_shared<scene::Mesh>();
    mesh->vertices = {{1, 0, 0}, {0, 2, 0}, {0, 0, -1}};
    mesh->triangles = {{0, 1, 2}};
    for (const auto &v : mesh->vertices)
        mesh->bounds.extend(v.cast<double>());
    scene::Body a;
    a.id = "A";
    a.pose.position = {10, 0, 0};
    a.pose.orientation = about(Eigen::Vector3d::UnitZ(), 90);
    a.mesh = mesh;
    s.bodies.push_back(a);
    scene::Body b;
    b.id = "B";
    b.pose.position = {0, 0, 5};
    b.placeholderSize = {0.2, 0.4, 0.6};
    s.bodies.push_back(b);
    scene::Geom sphere;
    sphere.shape = scene::GeomShape::Sphere;
    sphere.pose.position = {0, -3, 0};
    sphere.radius = 0.5;
    s.geoms.push_back(sphere);
    scene::Geom capsule;
    capsule.shape = scene::GeomShape::Capsule;
    capsule.pose.orientation = about(Eigen::Vector3d::UnitY(), 90);
    capsule.radius = 0.1;
    capsule.length = 2;
    s.geoms.push_back(capsule);
    return s;
}

} // namespace

class TestBounds : public QObject {
    Q_OBJECT
private slots:
    void meshesBoxesAndGeomsAsDrawn()
    {
        const Eigen::AlignedBox3d box = sceneBounds(handWorkedScene(), RenderStyle());
        QVERIFY(near(box.min(), {-1.1, -3.5, -1}));
        QVERIFY(near(box.max(), {10, 1, 5.3}));
    }

    // With meshes hidden, body A is drawn as its placeholder (0.1 m cube at (10,0,0)).
    void hiddenMeshesCountAsTheirPlaceholders()
    {
        RenderStyle style;
        style.showMeshes = false;
        const Eigen::AlignedBox3d box = sceneBounds(handWorkedScene(), style);
        QVERIFY(near(box.min(), {-1.1, -3.5, -0.5}));
        QVERIFY(near(box.max(), {10.05, 0.2, 5.3}));
    }

    void hiddenBodiesAndGeomsAreLeftOut()
    {
        RenderStyle style;
        style.showBodies = false;
        Eigen::AlignedBox3d box = sceneBounds(handWorkedScene(), style);
        QVERIFY(near(box.min(), {-1.1, -3.5, -0.5}));
        QVERIFY(near(box.max(), {1.1, 0.1, 0.5}));
        style.showGeoms = false;
        box = sceneBounds(handWorkedScene(), style);
        QVERIFY(box.isEmpty());
    }

    // A 2 m cube geom turned 45° about Z reaches √2 along X and Y.
    void turnedBoxGeomReachesItsCorners()
    {
        scene::Scene s;
        scene::Geom cube;
        cube.shape = scene::GeomShape::Box;
        cube.size = {2, 2, 2};
        cube.pose.position = {0, 0, 1};
        cube.pose.orientation = about(Eigen::Vector3d::UnitZ(), 45);
        s.geoms.push_back(cube);
        const Eigen::AlignedBox3d box = sceneBounds(s, RenderStyle());
        QVERIFY(near(box.min(), {-std::sqrt(2.0), -std::sqrt(2.0), 0}));
        QVERIFY(near(box.max(), {std::sqrt(2.0), std::sqrt(2.0), 2}));
    }

    // A body at the origin whose mesh lies far from it (as New from Geometry makes them): the
    // box is where the mesh is.
    void meshFarFromItsBodyIsWhereTheMeshIs()
    {
        scene::Scene s;
        auto mesh = std::make_shared<scene::Mesh>();
        mesh->vertices = {{4, 5, 0}, {6, 5, 0}, {5, 7, 2}};
        scene::Body body;
        body.mesh = mesh;
        s.bodies.push_back(body);
        const Eigen::AlignedBox3d box = sceneBounds(s, RenderStyle());
        QVERIFY(near(box.min(), {4, 5, 0}));
        QVERIFY(near(box.max(), {6, 7, 2}));
    }
};

QTEST_APPLESS_MAIN(TestBounds)
#include "tst_bounds.moc"
