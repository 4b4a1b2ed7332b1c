// SPDX-License-Identifier: GPL-3.0-or-later
// SceneBuilder: snapshots of a Simulation for drawing.
#include "SceneBuilder.h"

#include "config/StringGrammar.h"
#include "model/joints/FloatingHingeJoint.h"
#include "model/reporters/PositionReporter.h"
#include "sim/Simulation.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <filesystem>

namespace gaitsym {

namespace {

Eigen::Vector3d toEigen(const dReal *v)
{
    return {v[0], v[1], v[2]};
}

// Edge lengths of the uniform box with this mass and inertia (principal moments, sorted to
// the body's axes as closely as the eigenvectors allow). Small or inconsistent moments give a
// box no thinner than a tenth of its longest edge.
Eigen::Vector3d boxWithInertia(double mass, const Eigen::Matrix3d &inertia)
{
    const Eigen::Vector3d moments = inertia.diagonal();
    Eigen::Vector3d squares;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        squares[i] = 6.0 * (moments[j] + moments[k] - moments[i]) / mass;
    }
    Eigen::Vector3d size = squares.cwiseMax(0.0).cwiseSqrt();
    const double longest = size.maxCoeff();
    if (!(longest > 0) || !std::isfinite(longest))
        return Eigen::Vector3d::Constant(0.1);
    return size.cwiseMax(0.1 * longest);
}

} // namespace

const MeshCache::Entry &MeshCache::load(const std::string &path, const MeshLimits &limits)
{
    auto found = m_entries.find(path);
    if (found != m_entries.end())
        return found->second;
    Entry entry;
    auto mesh = loadTriangleMesh(path, limits, entry.error);
    if (mesh && mesh->triangles.empty()) {
        entry.error = "the file \"" + path + "\" holds no triangles";
        mesh.reset();
    }
    if (mesh)
        entry.mesh = std::make_shared<const TriangleMesh>(std::move(*mesh));
    return m_entries.emplace(path, std::move(entry)).first->second;
}

std::shared_ptr<scene::Mesh> makeSceneMesh(const TriangleMesh &mesh, const std::string &file)
{
    auto out = std::make_shared<scene::Mesh>();
    out->file = file;
    out->vertices.reserve(mesh.vertices.size());
    for (const auto &v : mesh.vertices) {
        out->vertices.push_back(v.cast<float>());
        out->bounds.extend(v);
    }
    out->triangles.reserve(mesh.triangles.size());
    for (const auto &t : mesh.triangles)
        out->triangles.push_back({std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])});
    return out;
}

SceneBuilder::SceneBuilder(Simulation &simulation, const SceneBuilderOptions &options,
                           MeshCache *cache)
    : m_simulation(simulation)
{
    MeshCache ownCache;
    MeshCache &meshes = cache ? *cache : ownCache;
    const ModelDescription &model = simulation.description();
    const std::string modelFolder = std::filesystem::path(model.fileName).parent_path().string();
    for (const auto &body : simulation.bodies()) {
        const BodyDescription &b = body->description();
        m_placeholderSizes.push_back(boxWithInertia(b.mass, b.inertia));
        std::shared_ptr<const scene::Mesh> drawn;
        if (options.loadMeshes && !b.graphicFile.empty()) {
            std::vector<std::string> tried;
            auto path = resolveMeshPath(b.graphicFile, options.graphicsRoot, modelFolder, &tried);
            if (!path) {
                std::string places;
                for (const auto &t : tried)
                    places += (places.empty() ? "" : ", ") + t;
                m_diagnostics.warning(b.location, "BODY", b.id, "GraphicFile",
                                      "cannot find the mesh file \"" + b.graphicFile +
                                          "\" (looked for " + places +
                                          "); the body is drawn as a box");
            } else if (const auto &entry = meshes.load(*path, options.meshLimits); !entry.mesh) {
                m_diagnostics.warning(b.location, "BODY", b.id, "GraphicFile",
                                      entry.error + "; the body is drawn as a box");
            } else {
                TriangleMesh mesh = *entry.mesh;
                mesh.scale(b.scale);
                if (b.clockwise)
                    mesh.reverseWinding();
                mesh.translate(b.offset);
                drawn = makeSceneMesh(mesh, *path);
            }
        }
        m_bodyMeshes.push_back(std::move(drawn));
    }
    for (const auto &joint : simulation.joints()) {
        Eigen::Vector3d local = Eigen::Vector3d::Zero();
        if (joint->type() == JointType::FloatingHinge && joint->body1()) {
            const BodyDescription &b1 = joint->body1()->description();
            local = b1.orientation.conjugate() * (joint->description().anchor - b1.position);
        }
        m_floatingHingeLocal.push_back(local);
    }
}

scene::Scene SceneBuilder::build()
{
    m_simulation.updateIdleStrapPaths();
    const Simulation &sim = m_simulation;
    scene::Scene s;
    s.time = sim.time();
    s.yUp = sim.global().yUp;
    s.trackBodyId = sim.description().trackBodyID;
    if (const Body *tracked = sim.findBody(s.trackBodyId))
        s.trackBodyPosition = tracked->position();

    for (size_t i = 0; i < sim.bodies().size(); ++i) {
        const Body &body = *sim.bodies()[i];
        scene::Body out;
        out.id = body.id();
        out.pose = {body.position(), body.orientation()};
        out.mesh = m_bodyMeshes[i];
        out.twoSided = body.description().badMesh;
        out.vertexSphereRadius = body.description().verticesAsSpheresRadius;
        out.placeholderSize = m_placeholderSizes[i];
        s.bodies.push_back(std::move(out));
    }

    for (const auto &geom : sim.geoms()) {
        const GeomDescription &d = geom->description();
        scene::Geom out;
        out.id = d.id;
        out.pose = {geom->position(), geom->orientation()};
        out.radius = d.radius;
        out.length = d.length;
        out.size = d.dimensions;
        out.shape = d.type == GeomType::Sphere           ? scene::GeomShape::Sphere
                    : d.type == GeomType::CappedCylinder ? scene::GeomShape::Capsule
                                                         : scene::GeomShape::Box;
        s.geoms.push_back(std::move(out));
    }
    for (const auto &c : sim.contacts()) {
        scene::Contact out;
        out.position = c->position;
        out.force = toEigen(c->feedback.f1);
        s.contacts.push_back(out);
    }

    for (const auto &muscle : sim.muscles()) {
        scene::Muscle out;
        out.id = muscle->id();
        out.path = muscle->strap().path();
        out.activation = muscle->activation();
        out.tension = muscle->tension();
        const StrapDescription &d = muscle->description().strap;
        if (d.type == StrapType::CylinderWrap || d.type == StrapType::TwoCylinderWrap) {
            const Body *cb = sim.findBody(d.cylinderBodyID);
            auto cylinder = [&](const Eigen::Vector3d &centre, double radius) {
                scene::WrapCylinder c;
                c.radius = std::abs(radius);
                c.pose.position = cb ? cb->pointToWorld(centre) : centre;
                c.pose.orientation =
                    cb ? cb->orientation() * d.cylinderOrientation : d.cylinderOrientation;
                out.cylinders.push_back(c);
            };
            cylinder(d.cylinderPosition, d.cylinderRadius);
            if (d.type == StrapType::TwoCylinderWrap)
                cylinder(d.cylinder2Position, d.cylinder2Radius);
        }
        if (out.path.size() >= 2) {
            const auto &p = out.path;
            const size_t n = p.size();
            Eigen::Vector3d a = p[1] - p[0], b = p[n - 2] - p[n - 1];
            if (a.norm() > 0)
                out.endForces.emplace_back(p[0], out.tension * a.normalized());
            if (b.norm() > 0)
                out.endForces.emplace_back(p[n - 1], out.tension * b.normalized());
        }
        s.muscles.push_back(std::move(out));
    }

    for (size_t i = 0; i < sim.joints().size(); ++i) {
        const Joint &joint = *sim.joints()[i];
        const dJointID j = joint.odeJoint();
        scene::Joint out;
        out.id = joint.id();
        dVector3 v;
        switch (joint.type()) {
        case JointType::Hinge:
            out.shape = scene::JointShape::Hinge;
            dJointGetHingeAnchor(j, v);
            out.anchor = toEigen(v);
            dJointGetHingeAxis(j, v);
            out.axis1 = toEigen(v);
            break;
        case JointType::FloatingHinge:
            out.shape = scene::JointShape::Hinge;
            out.anchor = joint.body1() ? joint.body1()->pointToWorld(m_floatingHingeLocal[i])
                                       : joint.description().anchor;
            out.axis1 = static_cast<const FloatingHingeJoint &>(joint).axis();
            break;
        case JointType::Ball:
            out.shape = scene::JointShape::Ball;
            dJointGetBallAnchor(j, v);
            out.anchor = toEigen(v);
            break;
        case JointType::Universal:
            out.shape = scene::JointShape::Universal;
            dJointGetUniversalAnchor(j, v);
            out.anchor = toEigen(v);
            dJointGetUniversalAxis1(j, v);
            out.axis1 = toEigen(v);
            dJointGetUniversalAxis2(j, v);
            out.axis2 = toEigen(v);
            break;
        case JointType::Slider:
            out.shape = scene::JointShape::Slider;
            out.end1 = joint.body1() ? joint.body1()->position() : Eigen::Vector3d::Zero();
            out.end2 = joint.body2() ? joint.body2()->position() : Eigen::Vector3d::Zero();
            out.anchor = 0.5 * (out.end1 + out.end2);
            dJointGetSliderAxis(j, v);
            out.axis1 = toEigen(v);
            break;
        case JointType::Fixed:
        case JointType::AMotor:
            out.shape = scene::JointShape::None;
            break;
        }
        s.joints.push_back(std::move(out));
    }

    for (const auto &reporter : sim.reporters()) {
        scene::Marker m;
        m.id = reporter->id();
        m.kind = scene::MarkerKind::Reporter;
        const ReporterDescription &d = reporter->description();
        const Body *b = reporter->body();
        m.position = b ? b->pointToWorld(d.offset) : d.offset;
        s.markers.push_back(std::move(m));
    }
    for (const auto &marker : sim.description().markers) {
        scene::Marker m;
        m.id = marker.id;
        m.kind = scene::MarkerKind::Marker;
        const Body *b = sim.findBody(marker.bodyID);
        if (b) {
            const BodyDescription &bd = b->description();
            m.position =
                b->pointToWorld(bd.orientation.conjugate() * (marker.worldPosition - bd.position));
        } else {
            m.position = marker.worldPosition;
        }
        s.markers.push_back(std::move(m));
    }
    for (const auto &target : sim.dataTargets()) {
        const DataTargetDescription &d = target->description();
        if (!d.visible || d.type != DataTargetType::Vector)
            continue;
        // Every target position, and the next one in time marked as current.
        bool currentMarked = false;
        for (size_t k = 0; k < d.times.size() && 3 * k + 2 < d.values.size(); ++k) {
            scene::Marker m;
            m.id = d.id;
            m.position = {d.values[3 * k], d.values[3 * k + 1], d.values[3 * k + 2]};
            m.kind = scene::MarkerKind::DataTarget;
            if (!currentMarked && d.times[k] >= s.time - 0.5 * sim.stepSize()) {
                m.kind = scene::MarkerKind::DataTargetCurrent;
                currentMarked = true;
            }
            s.markers.push_back(std::move(m));
        }
    }

    for (const auto &plane : sim.description().planes) {
        scene::Plane p;
        p.normal = plane.plane.head<3>();
        p.offset = plane.plane[3];
        s.planes.push_back(p);
    }
    return s;
}

} // namespace gaitsym
