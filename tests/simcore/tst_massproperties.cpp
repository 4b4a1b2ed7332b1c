// SPDX-License-Identifier: GPL-3.0-or-later
// Mass properties from meshes (BODY Density): exact polyhedral integrals against analytic
// solids, the body placement, winding and closedness checks, and the model-state round trip.
#include "TestModels.h"
#include "TestRegistry.h"

#include "mesh/MassProperties.h"

#include <Eigen/LU>

#include <QFile>
#include <QTemporaryDir>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

using Faces = std::vector<std::array<int, 3>>; // 0-based, anticlockwise seen from outside

// Writes an OBJ file (1-based indices) and returns its path.
std::string writeObj(const QTemporaryDir &dir, const std::string &name,
                     const std::vector<Eigen::Vector3d> &vertices, const Faces &faces)
{
    const std::string path = dir.filePath(QString::fromStdString(name)).toStdString();
    std::ofstream out(path);
    char line[200];
    for (const auto &v : vertices) {
        std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
        out << line;
    }
    for (const auto &f : faces)
        out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
    return path;
}

// The box [0,1]^3 mapped by x -> centre + R (size .* (x - 0.5)), wound outwards.
TriangleMesh box(const Eigen::Vector3d &size = Eigen::Vector3d::Ones(),
                 const Eigen::Vector3d &centre = Eigen::Vector3d::Constant(0.5),
                 const Eigen::Matrix3d &R = Eigen::Matrix3d::Identity())
{
    TriangleMesh m;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d unit(i & 1, (i >> 1) & 1, (i >> 2) & 1);
        m.vertices.push_back(centre +
                             R * (size.cwiseProduct(unit - Eigen::Vector3d::Constant(0.5))));
    }
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return m;
}

// A UV sphere of radius r about the origin with `rings` latitude bands.
TriangleMesh sphere(double r, int rings)
{
    TriangleMesh m;
    const int segments = 2 * rings;
    m.vertices.emplace_back(0, 0, r);
    for (int i = 1; i < rings; ++i) {
        const double theta = M_PI * i / rings;
        for (int j = 0; j < segments; ++j) {
            const double phi = 2 * M_PI * j / segments;
            m.vertices.emplace_back(r * std::sin(theta) * std::cos(phi),
                                    r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
        }
    }
    m.vertices.emplace_back(0, 0, -r);
    const int south = int(m.vertices.size()) - 1;
    auto at = [&](int ring, int j) { return 1 + (ring - 1) * segments + (j % segments); };
    for (int j = 0; j < segments; ++j) {
        m.triangles.push_back({0, at(1, j), at(1, j + 1)});
        for (int i = 1; i < rings - 1; ++i) {
            m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
        m.triangles.push_back({at(rings - 1, j), south, at(rings - 1, j + 1)});
    }
    return m;
}

std::string densityBody(const std::string &id, const std::string &mesh,
                        const std::string &extra = "")
{
    return "<BODY ID=\"" + id + "\" GraphicFile=\"" + mesh + "\" Density=\"1000\" " + extra +
           " LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n";
}

double maxDifference(const Eigen::Matrix3d &a, const Eigen::Matrix3d &b)
{
    return (a - b).cwiseAbs().maxCoeff();
}

} // namespace

class TestMassProperties : public QObject {
    Q_OBJECT

private slots:
    void unitCubeHasMassOneTonneAndMomentsOfASixth()
    {
        QTemporaryDir dir;
        const TriangleMesh cube = box();
        QVERIFY(checkClosure(cube).closed());
        const std::string obj = writeObj(dir, "cube.obj", cube.vertices, cube.triangles);
        const ModelDescription d = parse(model(densityBody("Ball", obj)));
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const BodyDescription &b = d.bodies[0];
        QVERIFY(std::abs(b.mass - 1000) < 1e-9);
        const Eigen::Matrix3d expected = Eigen::Matrix3d::Identity() * 1000.0 / 6.0;
        QVERIFY2(maxDifference(b.inertia, expected) < 1e-9,
                 qPrintable(QString::number(maxDifference(b.inertia, expected))));
        // The body sits at the mesh's centre of mass, and the mesh is offset back onto it.
        QVERIFY((b.position - Eigen::Vector3d::Constant(0.5)).norm() < 1e-12);
        QVERIFY((b.offset + Eigen::Vector3d::Constant(0.5)).norm() < 1e-12);
        QVERIFY(b.orientation.isApprox(Eigen::Quaterniond::Identity()));
    }

    void scaleAppliesPerAxis()
    {
        QTemporaryDir dir;
        const TriangleMesh cube = box();
        const std::string obj = writeObj(dir, "cube.obj", cube.vertices, cube.triangles);
        const ModelDescription d = parse(model(densityBody("Ball", obj, "Scale=\"2 1 3\"")));
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        const BodyDescription &b = d.bodies[0];
        QVERIFY(std::abs(b.mass - 6000) < 1e-8);
        QVERIFY(std::abs(b.inertia(0, 0) - 6000.0 / 12 * (1 + 9)) < 1e-8);
        QVERIFY(std::abs(b.inertia(1, 1) - 6000.0 / 12 * (4 + 9)) < 1e-8);
        QVERIFY(std::abs(b.inertia(2, 2) - 6000.0 / 12 * (4 + 1)) < 1e-8);
        QVERIFY((b.position - Eigen::Vector3d(1, 0.5, 1.5)).norm() < 1e-12);
    }

    void fineSphereConvergesToTwoFifthsMR2()
    {
        const double r = 0.3;
        const TriangleMesh mesh = sphere(r, 96);
        QVERIFY(checkClosure(mesh).closed());
        const MassProperties mp = computeMassProperties(mesh, 1000);
        const double exactVolume = 4.0 / 3.0 * M_PI * r * r * r;
        QVERIFY(std::abs(mp.volume - exactVolume) / exactVolume < 0.005);
        const double expected = 0.4 * mp.mass * r * r;
        for (int i = 0; i < 3; ++i)
            QVERIFY2(std::abs(mp.inertia(i, i) - expected) / expected < 0.005,
                     qPrintable(QString::number(mp.inertia(i, i) / expected)));
        QVERIFY(mp.centreOfMass.norm() < 1e-12);

        // The same through the file and the parser (assimp reads single precision).
        QTemporaryDir dir;
        const std::string obj = writeObj(dir, "sphere.obj", mesh.vertices, mesh.triangles);
        const ModelDescription d = parse(model(densityBody("Ball", obj)));
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        QVERIFY(std::abs(d.bodies[0].mass - mp.mass) / mp.mass < 1e-6);
        QVERIFY(std::abs(d.bodies[0].inertia(2, 2) - expected) / expected < 0.005);
    }

    void offsetRotatedBoxGivesAnalyticCentreAndTensor()
    {
        const Eigen::Vector3d size(0.4, 0.1, 0.25), centre(1.5, -2.0, 0.75);
        const Eigen::Matrix3d R =
            Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        const double m = 500 * size.prod();
        const Eigen::Vector3d principal(m / 12 * (size.y() * size.y() + size.z() * size.z()),
                                        m / 12 * (size.x() * size.x() + size.z() * size.z()),
                                        m / 12 * (size.x() * size.x() + size.y() * size.y()));
        const Eigen::Matrix3d expected = R * principal.asDiagonal() * R.transpose();
        QVERIFY(std::abs(expected(0, 1)) > 1e-4); // the rotation makes real products

        const MassProperties mp = computeMassProperties(box(size, centre, R), 500);
        QVERIFY(std::abs(mp.mass - m) < 1e-12);
        QVERIFY((mp.centreOfMass - centre).norm() < 1e-12);
        QVERIFY2(maxDifference(mp.inertia, expected) < 1e-14,
                 qPrintable(QString::number(maxDifference(mp.inertia, expected))));

        // Parallel axis: the tensor about the origin is the central one plus m(|c|^2 1 - c cT).
        Eigen::Matrix3d aboutOrigin = Eigen::Matrix3d::Zero();
        {
            // Integrate with the reference point at the origin: one tetrahedron per triangle.
            const TriangleMesh b = box(size, centre, R);
            Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
            Eigen::Matrix3d canonical;
            canonical << 2, 1, 1, 1, 2, 1, 1, 1, 2;
            for (const auto &t : b.triangles) {
                Eigen::Matrix3d A;
                A << b.vertices[t[0]], b.vertices[t[1]], b.vertices[t[2]];
                C += A.determinant() / 120.0 * A * canonical * A.transpose();
            }
            aboutOrigin = 500 * (C.trace() * Eigen::Matrix3d::Identity() - C);
        }
        const Eigen::Matrix3d shifted =
            expected +
            m * (centre.squaredNorm() * Eigen::Matrix3d::Identity() - centre * centre.transpose());
        QVERIFY(maxDifference(aboutOrigin, shifted) < 1e-12);

        // Through the parser, from an OBJ file.
        QTemporaryDir dir;
        const TriangleMesh b = box(size, centre, R);
        const std::string obj = writeObj(dir, "box.obj", b.vertices, b.triangles);
        const ModelDescription d =
            parse(model("<BODY ID=\"Ball\" GraphicFile=\"" + obj +
                        "\" Density=\"500\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>"));
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        QVERIFY((d.bodies[0].position - centre).norm() < 1e-6);
        QVERIFY(maxDifference(d.bodies[0].inertia, expected) < 1e-6 * principal.maxCoeff());
    }

    void reversedWindingIsCaughtAndClockwiseRestoresIt()
    {
        QTemporaryDir dir;
        const TriangleMesh cube = box(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0.2, 0.3));
        TriangleMesh reversed = cube;
        reversed.reverseWinding();
        const std::string good = writeObj(dir, "good.obj", cube.vertices, cube.triangles);
        const std::string bad = writeObj(dir, "bad.obj", reversed.vertices, reversed.triangles);

        const ModelDescription wrong = parse(model(densityBody("Ball", bad)));
        QVERIFY(wrong.diagnostics.hasErrors());
        QVERIFY2(contains(wrong, "Clockwise=\"true\"") && contains(wrong, "bad.obj") &&
                     contains(wrong, "BODY \"Ball\""),
                 wrong.diagnostics.formatAll().c_str());
        QVERIFY(contains(wrong, "encloses a volume of -6"));

        const ModelDescription fixed = parse(model(densityBody("Ball", bad, "Clockwise=\"true\"")));
        const ModelDescription original = parse(model(densityBody("Ball", good)));
        QVERIFY2(!fixed.diagnostics.hasErrors(), fixed.diagnostics.formatAll().c_str());
        QVERIFY(!original.diagnostics.hasErrors());
        QCOMPARE(fixed.bodies[0].mass, original.bodies[0].mass);
        QCOMPARE(fixed.bodies[0].position, original.bodies[0].position);
        QVERIFY(maxDifference(fixed.bodies[0].inertia, original.bodies[0].inertia) == 0);

        // Clockwise on a mesh that was right to begin with is caught the other way round.
        const ModelDescription twice =
            parse(model(densityBody("Ball", good, "Clockwise=\"true\"")));
        QVERIFY(contains(twice, "Clockwise=\"false\""));
    }

    void laterElementsSeeTheMovedBody()
    {
        // A joint anchored in the Density body's frame lands where the mesh puts the body.
        QTemporaryDir dir;
        const TriangleMesh cube = box(Eigen::Vector3d::Ones(), Eigen::Vector3d(2, 0, 1));
        const std::string obj = writeObj(dir, "cube.obj", cube.vertices, cube.triangles);
        const ModelDescription d =
            parse(model(densityBody("Ball", obj, "Position=\"9 9 9\" Quaternion=\"30d 0 0 1\"") +
                        "<JOINT ID=\"J\" Type=\"Ball\" Body1ID=\"Ball\" Body2ID=\"World\" "
                        "BallAnchor=\"Ball 0 0 0.5\"/>\n"));
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        QVERIFY((d.joints[0].anchor - Eigen::Vector3d(2, 0, 1.5)).norm() < 1e-12);
    }

    void meshIsFoundBesideTheModelFile()
    {
        QTemporaryDir dir;
        const TriangleMesh cube = box();
        writeObj(dir, "cube.obj", cube.vertices, cube.triangles);
        const std::string modelPath = dir.filePath("model.xml").toStdString();
        const ModelDescription d =
            parseModelText(model(densityBody("Ball", "cube.obj")), modelPath, ParseOptions());
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        QVERIFY(std::abs(d.bodies[0].mass - 1000) < 1e-9);

        // -g is searched first.
        QTemporaryDir other;
        const TriangleMesh big = box(Eigen::Vector3d::Constant(2));
        writeObj(other, "cube.obj", big.vertices, big.triangles);
        ParseOptions options;
        options.graphicsRoot = other.path().toStdString();
        const ModelDescription g =
            parseModelText(model(densityBody("Ball", "cube.obj")), modelPath, options);
        QVERIFY(std::abs(g.bodies[0].mass - 8000) < 1e-9);
    }

    void modelStateCarriesTheComputedMassProperties()
    {
        QTemporaryDir dir;
        const TriangleMesh cube =
            box(Eigen::Vector3d(0.2, 0.3, 0.4), Eigen::Vector3d(0, 0, 1),
                Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix());
        const std::string obj = writeObj(dir, "cube.obj", cube.vertices, cube.triangles);
        auto sim = load(model(densityBody("Ball", obj)));
        QVERIFY(sim);
        const std::string path = dir.filePath("state.xml").toStdString();
        std::string message;
        QVERIFY2(sim->writeModelState(path, ModelStateForm::World, false, message),
                 message.c_str());
        QVERIFY(QFile::remove(QString::fromStdString(obj))); // the state needs no mesh
        const ModelDescription state = parseModelFile(path, ParseOptions());
        QVERIFY2(!state.diagnostics.hasErrors(), state.diagnostics.formatAll().c_str());
        const BodyDescription &a = sim->bodies()[0]->description(), &b = state.bodies[0];
        QCOMPARE(b.density, -1.0);
        QVERIFY(std::abs(a.mass - b.mass) < 1e-12);
        QVERIFY(maxDifference(a.inertia, b.inertia) < 1e-15);
        QVERIFY((a.position - b.position).norm() < 1e-12);
        QVERIFY((a.offset - b.offset).norm() < 1e-12);
        QVERIFY((b.offset + Eigen::Vector3d(0, 0, 1)).norm() < 1e-6);
    }

    void solidsTouchingAlongAnEdgeAreAccepted()
    {
        // Two unit cubes sharing one edge: four triangles meet there, in opposite pairs.
        QTemporaryDir dir;
        TriangleMesh both = box();
        const TriangleMesh second = box(Eigen::Vector3d::Ones(), Eigen::Vector3d(1.5, 1.5, 0.5));
        for (const auto &v : second.vertices)
            both.vertices.push_back(v);
        for (const auto &t : second.triangles)
            both.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
        const std::string obj = writeObj(dir, "two.obj", both.vertices, both.triangles);
        const ModelDescription d = parse(model(densityBody("Ball", obj)));
        QVERIFY2(!d.diagnostics.hasErrors(), d.diagnostics.formatAll().c_str());
        QVERIFY(contains(d, "touches itself along 1 edge(s)"));
        QVERIFY(std::abs(d.bodies[0].mass - 2000) < 1e-9);
        QVERIFY((d.bodies[0].position - Eigen::Vector3d(1, 1, 0.5)).norm() < 1e-12);

        // A fin: a third triangle on one of the cube's edges.
        TriangleMesh fin = box();
        fin.vertices.emplace_back(-1, -1, 0.5);
        fin.triangles.push_back({0, 1, 8});
        const std::string finned = writeObj(dir, "fin.obj", fin.vertices, fin.triangles);
        const ModelDescription f = parse(model(densityBody("Ball", finned)));
        QVERIFY2(contains(f, "do not pair up") && contains(f, "2 edge(s) belong to only one"),
                 f.diagnostics.formatAll().c_str());
    }

    void badMeshesGiveLocatedErrors()
    {
        QTemporaryDir dir;
        // No GraphicFile at all.
        const ModelDescription none =
            parse(model("<BODY ID=\"Ball\" Density=\"1000\" LinearVelocity=\"0 0 0\" "
                        "AngularVelocity=\"0 0 0\"/>\n"));
        QVERIFY(none.diagnostics.hasErrors());
        QVERIFY2(contains(none, "test.xml:5:") && contains(none, "no GraphicFile"),
                 none.diagnostics.formatAll().c_str());

        // A file that does not exist.
        const ModelDescription missing = parse(model(densityBody("Ball", "/nonexistent/x.obj")));
        QVERIFY(contains(missing, "cannot find the mesh file"));

        // Vertices but no triangles.
        const std::string empty = writeObj(dir, "empty.obj", box().vertices, {});
        const ModelDescription noTriangles = parse(model(densityBody("Ball", empty)));
        QVERIFY2(noTriangles.diagnostics.hasErrors() && contains(noTriangles, "empty.obj"),
                 noTriangles.diagnostics.formatAll().c_str());

        // A cube with one triangle missing has three boundary edges.
        TriangleMesh holed = box();
        holed.triangles.pop_back();
        const std::string hole = writeObj(dir, "hole.obj", holed.vertices, holed.triangles);
        const ModelDescription holes = parse(model(densityBody("Ball", hole)));
        QVERIFY2(contains(holes, "hole.obj") && contains(holes, "3 edge(s) belong to only one") &&
                     contains(holes, "BODY \"Ball\"") && contains(holes, "Clockwise"),
                 holes.diagnostics.formatAll().c_str());

        // One triangle turned over: mixed winding.
        TriangleMesh mixed = box();
        std::swap(mixed.triangles[3][1], mixed.triangles[3][2]);
        const std::string flip = writeObj(dir, "mixed.obj", mixed.vertices, mixed.triangles);
        const ModelDescription mixedWinding = parse(model(densityBody("Ball", flip)));
        QVERIFY2(contains(mixedWinding, "mixed winding"),
                 mixedWinding.diagnostics.formatAll().c_str());

        // Not a mesh at all.
        const std::string junk = dir.filePath("junk.obj").toStdString();
        std::ofstream(junk) << "this is not\n\x01\x02 an obj file f f f\n";
        const ModelDescription garbage = parse(model(densityBody("Ball", junk)));
        QVERIFY(garbage.diagnostics.hasErrors());

        // Over the triangle limit.
        const std::string cube = writeObj(dir, "cube.obj", box().vertices, box().triangles);
        ParseOptions options;
        options.meshLimits.maxTriangles = 5;
        const ModelDescription limited =
            parseModelText(model(densityBody("Ball", cube)), "test.xml", options);
        QVERIFY2(contains(limited, "more than the mesh limits"),
                 limited.diagnostics.formatAll().c_str());
    }
};

GAITSYM_REGISTER_TEST(TestMassProperties)
#include "tst_massproperties.moc"
