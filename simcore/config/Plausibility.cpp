// SPDX-License-Identifier: GPL-3.0-or-later
// Plausibility: the named checks of a model's start pose, each a warning with the element, the
// numbers and what would be plausible.
#include "Plausibility.h"

#include "StringGrammar.h"
#include "mesh/MassProperties.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

namespace gaitsym {

namespace {

const char *const kHingeNoStops = "hinge-no-stops";
const char *const kImplausibleDensity = "implausible-density";
const char *const kInertiaVsMesh = "inertia-vs-mesh";
const char *const kAnchorFar = "anchor-far";
const char *const kAttachmentFar = "attachment-far";
const char *const kOutsideBounds = "outside-bounds";
const char *const kNoContacts = "no-contacts";
const char *const kBelowFloor = "below-floor";
const char *const kUndrivenMuscles = "undriven-muscles";

// A body's extent in its own frame: an axis-aligned box about its origin (the centre of mass).
struct Extent {
    Eigen::Vector3d low = Eigen::Vector3d::Zero(), high = Eigen::Vector3d::Zero();
    bool fromMesh = false;

    double size() const { return 0.5 * (high - low).maxCoeff(); }
    // Distance from a point in the body's frame to the box (0 inside it).
    double distance(const Eigen::Vector3d &p) const
    {
        return (low - p).cwiseMax(p - high).cwiseMax(0.0).norm();
    }
};

// The semi-axes of the uniform solid ellipsoid with these principal moments per unit mass:
// I1 = (b² + c²)/5 and so on, so a² = 5 (I2 + I3 − I1) / 2.
Eigen::Vector3d ellipsoidSemiAxes(const Eigen::Vector3d &momentsPerMass)
{
    const double sum = momentsPerMass.sum();
    Eigen::Vector3d axes;
    for (int i = 0; i < 3; ++i)
        axes[i] = std::sqrt(std::max(0.0, 2.5 * (sum - 2 * momentsPerMass[i])));
    return axes;
}

Eigen::Vector3d principalMoments(const Eigen::Matrix3d &inertia)
{
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia, Eigen::EigenvaluesOnly)
        .eigenvalues();
}

std::string threeNumbers(const Eigen::Vector3d &v)
{
    return formatNumber(v[0]) + ", " + formatNumber(v[1]) + " and " + formatNumber(v[2]);
}

class Checker {
public:
    Checker(const ModelDescription &model, const PlausibilityLimits &limits,
            const std::vector<std::string> &ignored, DiagnosticList &out)
        : m_model(model), m_limits(limits), m_ignored(ignored), m_out(out)
    {
        m_ignored.insert(m_ignored.end(), model.ignoredWarnings.begin(),
                         model.ignoredWarnings.end());
    }

    bool wanted(const char *check) const
    {
        return std::find(m_ignored.begin(), m_ignored.end(), check) == m_ignored.end();
    }

    void warn(const char *check, const SourceLocation &where, const std::string &element,
              const std::string &id, const std::string &attribute, const std::string &message)
    {
        if (!wanted(check))
            return;
        Diagnostic d{Severity::Warning, where, element, id, attribute, message, check};
        m_out.add(std::move(d));
    }

    // The meshes, read once per file, placed in their bodies' frames (Scale, then Offset).
    void readMeshes(const PlausibilityInputs &inputs)
    {
        const std::string folder = std::filesystem::path(m_model.fileName).parent_path().string();
        std::map<std::string, std::shared_ptr<const TriangleMesh>> files;
        auto read = [&](const std::string &path) -> std::shared_ptr<const TriangleMesh> {
            if (inputs.readMesh)
                return inputs.readMesh(path);
            std::string error;
            auto mesh = loadTriangleMesh(path, inputs.meshLimits, error);
            return mesh ? std::make_shared<const TriangleMesh>(std::move(*mesh)) : nullptr;
        };
        for (const BodyDescription &b : m_model.bodies) {
            std::optional<TriangleMesh> placed;
            if (!b.graphicFile.empty())
                if (auto path = resolveMeshPath(b.graphicFile, inputs.graphicsRoot, folder)) {
                    auto found = files.find(*path);
                    if (found == files.end())
                        found = files.emplace(*path, read(*path)).first;
                    if (found->second && !found->second->vertices.empty()) {
                        placed = *found->second;
                        placed->scale(b.scale);
                        if (b.clockwise)
                            placed->reverseWinding();
                        placed->translate(b.offset);
                    }
                }
            m_meshes.push_back(std::move(placed));
        }
    }

    void computeExtents()
    {
        for (size_t i = 0; i < m_model.bodies.size(); ++i) {
            const BodyDescription &b = m_model.bodies[i];
            Extent e;
            if (i < m_meshes.size() && m_meshes[i]) {
                e.low = e.high = m_meshes[i]->vertices.front();
                for (const auto &v : m_meshes[i]->vertices) {
                    e.low = e.low.cwiseMin(v);
                    e.high = e.high.cwiseMax(v);
                }
                e.fromMesh = true;
            } else {
                // The inertia ellipsoid's box in the body's axes.
                Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(b.inertia / b.mass);
                const Eigen::Vector3d axes = ellipsoidSemiAxes(solver.eigenvalues());
                Eigen::Vector3d half = Eigen::Vector3d::Zero();
                for (int k = 0; k < 3; ++k)
                    half += (solver.eigenvectors().col(k) * axes[k]).cwiseAbs();
                e.low = -half;
                e.high = half;
            }
            m_extents.push_back(e);
        }
    }

    void hingeStops()
    {
        for (const JointDescription &j : m_model.joints) {
            if (j.type != JointType::Hinge && j.type != JointType::FloatingHinge)
                continue;
            // ODE ignores a stop beyond ±π (after StartAngleReference), as GaitSym 2014 did.
            const double lo = j.loStop - j.startReference, hi = j.hiStop - j.startReference;
            std::string free;
            if (!j.hasStops)
                free = "has no stops (ParamLoStop, ParamHiStop), so it swings freely";
            else if (lo < -M_PI && hi > M_PI)
                free = "has stops beyond ±π (" + formatNumber(lo) + " and " + formatNumber(hi) +
                       " rad from its start), which are ignored, so it swings freely";
            else if (lo < -M_PI)
                free = "has its low stop beyond −π (" + formatNumber(lo) +
                       " rad from its start), which is ignored, so it swings freely that way";
            else if (hi > M_PI)
                free = "has its high stop beyond π (" + formatNumber(hi) +
                       " rad from its start), which is ignored, so it swings freely that way";
            if (!free.empty())
                warn(kHingeNoStops, j.location, "JOINT", j.id, "",
                     "the " + j.typeName + " " + free +
                         "; plausible: stops within ±π of the start angle");
        }
    }

    void density()
    {
        for (const BodyDescription &b : m_model.bodies) {
            const Eigen::Vector3d axes = ellipsoidSemiAxes(principalMoments(b.inertia) / b.mass);
            const double volume = 4.0 / 3.0 * M_PI * axes.prod();
            const double rho = volume > 0 ? b.mass / volume : kInfinity;
            if (rho >= m_limits.minDensity && rho <= m_limits.maxDensity)
                continue;
            warn(kImplausibleDensity, b.location, "BODY", b.id, "MOI",
                 "the solid ellipsoid with this mass (" + formatNumber(b.mass) +
                     " kg) and these principal moments has semi-axes " + threeNumbers(axes) +
                     " m and a density of " + formatNumber(rho) + " kg/m^3; plausible: " +
                     formatNumber(m_limits.minDensity) + " to " +
                     formatNumber(m_limits.maxDensity) + " kg/m^3 (--plausible-density)");
        }
    }

    void inertiaAgainstMesh()
    {
        for (size_t i = 0; i < m_model.bodies.size(); ++i) {
            const BodyDescription &b = m_model.bodies[i];
            if (i >= m_meshes.size() || !m_meshes[i] || b.density > 0)
                continue; // Density's inertia is the mesh's own
            const TriangleMesh &mesh = *m_meshes[i];
            // Only a closed surface has a volume to compare with.
            if (!checkClosure(mesh).closed())
                continue;
            MassProperties mp = computeMassProperties(mesh, 1.0);
            if (!(std::abs(mp.volume) > 0))
                continue;
            // Wound inside out, every integral changes sign; the shape is the same.
            if (mp.volume < 0) {
                mp.mass = -mp.mass;
                mp.inertia = -mp.inertia;
            }
            const Eigen::Vector3d own = principalMoments(b.inertia) / b.mass;
            const Eigen::Vector3d meshes = principalMoments(mp.inertia) / mp.mass;
            double worst = 1;
            for (int k = 0; k < 3; ++k) {
                const double r = own[k] / meshes[k];
                worst = std::max(worst, std::isfinite(r) && r > 0 ? std::max(r, 1 / r) : kInfinity);
            }
            if (worst <= m_limits.inertiaMeshFactor)
                continue;
            warn(kInertiaVsMesh, b.location, "BODY", b.id, "MOI",
                 "the principal moments per unit mass (" + threeNumbers(own) +
                     " m^2) differ from those of its mesh \"" + b.graphicFile +
                     "\" at uniform density (" + threeNumbers(meshes) + " m^2) by a factor of " +
                     formatNumber(worst) + "; plausible: within a factor of " +
                     formatNumber(m_limits.inertiaMeshFactor) + " (--inertia-mesh-factor)");
        }
    }

    // How far a world point is from a body's extent, in multiples of the body's size.
    double relativeDistance(size_t body, const Eigen::Vector3d &world) const
    {
        const BodyDescription &b = m_model.bodies[body];
        const Eigen::Vector3d local = b.orientation.conjugate() * (world - b.position);
        const Extent &e = m_extents[body];
        return e.distance(local) / std::max(e.size(), 1e-12);
    }

    std::optional<size_t> bodyIndex(const std::string &id) const
    {
        for (size_t i = 0; i < m_model.bodies.size(); ++i)
            if (m_model.bodies[i].id == id)
                return i;
        return std::nullopt;
    }

    std::string extentWord(size_t body) const
    {
        return m_extents[body].fromMesh ? "its mesh's bounds" : "its inertia ellipsoid";
    }

    void anchors()
    {
        for (const JointDescription &j : m_model.joints) {
            std::vector<size_t> bodies;
            for (const std::string *id : {&j.body1ID, &j.body2ID})
                if (auto i = bodyIndex(*id))
                    bodies.push_back(*i);
            // Only these joints have an anchor; a FloatingHinge, Slider, Fixed or AMotor has none.
            if (bodies.empty() || (j.type != JointType::Hinge && j.type != JointType::Ball &&
                                   j.type != JointType::Universal))
                continue;
            std::string parts;
            bool near = false;
            for (size_t i : bodies) {
                const double d = relativeDistance(i, j.anchor);
                near = near || d <= m_limits.anchorDistance;
                parts += (parts.empty() ? "" : " and ") + formatNumber(d) + " times the size of " +
                         m_model.bodies[i].id + " from " + extentWord(i);
            }
            if (near)
                continue;
            warn(kAnchorFar, j.location, "JOINT", j.id, "",
                 "the anchor " + formatVector(j.anchor) + " is " + parts +
                     "; plausible: within " + formatNumber(m_limits.anchorDistance) +
                     " times the size of " + (bodies.size() > 1 ? "one of its bodies" : "its body") +
                     " (--anchor-distance)");
        }
    }

    void attachments()
    {
        for (const MuscleDescription &m : m_model.muscles) {
            std::vector<std::pair<std::string, const AttachmentDescription *>> points = {
                {"origin", &m.strap.origin}, {"insertion", &m.strap.insertion}};
            for (size_t k = 0; k < m.strap.viaPoints.size(); ++k)
                points.push_back({"via point " + std::to_string(k + 1), &m.strap.viaPoints[k]});
            for (const auto &[what, point] : points) {
                auto body = bodyIndex(point->bodyID);
                if (!body)
                    continue;
                const double d = relativeDistance(*body, point->world);
                if (d <= m_limits.attachmentDistance)
                    continue;
                warn(kAttachmentFar, m.location, "MUSCLE", m.id, "",
                     "the " + what + " " + formatVector(point->world) + " is " + formatNumber(d) +
                         " times the size of " + point->bodyID + " from " + extentWord(*body) +
                         "; plausible: within " + formatNumber(m_limits.attachmentDistance) +
                         " times (--attachment-distance)");
            }
        }
    }

    void bounds()
    {
        for (const BodyDescription &b : m_model.bodies) {
            for (int k = 0; k < 3; ++k) {
                const double p = b.position[k];
                if (p >= b.positionLowBound[k] && p <= b.positionHighBound[k])
                    continue;
                warn(kOutsideBounds, b.location, "BODY", b.id,
                     p < b.positionLowBound[k] ? "PositionLowBound" : "PositionHighBound",
                     std::string("the centre of mass starts at ") + "xyz"[k] + " = " +
                         formatNumber(p) + ", outside its bounds " +
                         formatNumber(b.positionLowBound[k]) + " to " +
                         formatNumber(b.positionHighBound[k]) +
                         ", so the run aborts on its first step");
                break;
            }
        }
    }

    // The height of a geom's lowest point above a plane a x + b y + c z = d (ODE's form, with a
    // unit normal): negative when it starts inside the floor.
    static double lowestHeight(const GeomDescription &g, const BodyDescription &b,
                               const Eigen::Vector4d &plane)
    {
        const Eigen::Vector3d n = plane.head<3>();
        const Eigen::Quaterniond q = b.orientation * g.offsetOrientation;
        const Eigen::Vector3d centre = b.position + b.orientation * g.offset;
        auto height = [&](const Eigen::Vector3d &p) { return n.dot(p) - plane[3]; };
        switch (g.type) {
        case GeomType::Sphere:
            return height(centre) - g.radius;
        case GeomType::CappedCylinder: {
            const Eigen::Vector3d axis = q * Eigen::Vector3d::UnitZ() * (0.5 * g.length);
            return std::min(height(centre + axis), height(centre - axis)) - g.radius;
        }
        case GeomType::Box: {
            double lowest = kInfinity;
            for (int c = 0; c < 8; ++c) {
                const Eigen::Vector3d corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5,
                                             c & 4 ? 0.5 : -0.5);
                lowest = std::min(lowest, height(centre + q * corner.cwiseProduct(g.dimensions)));
            }
            return lowest;
        }
        }
        return kInfinity;
    }

    void floor()
    {
        const bool gravity = m_model.global.gravity.norm() > 0;
        std::vector<const GeomDescription *> contacts;
        for (const GeomDescription &g : m_model.geoms)
            if (bodyIndex(g.bodyID))
                contacts.push_back(&g);
        for (const PlaneDescription &plane : m_model.planes) {
            const Eigen::Vector3d n = plane.plane.head<3>();
            // A floor: a plane whose normal points against gravity.
            if (!gravity || n.dot(m_model.global.gravity) >= 0)
                continue;
            if (contacts.empty())
                warn(kNoContacts, plane.location, "ENVIRONMENT", "", "Plane",
                     "there is gravity and a floor, but no GEOM on any body, so nothing "
                     "touches the floor and the model falls through it; plausible: contact "
                     "geoms on the feet");
            for (const BodyDescription &b : m_model.bodies) {
                const double h = n.dot(b.position) - plane.plane[3];
                if (h < 0)
                    warn(kBelowFloor, b.location, "BODY", b.id, "Position",
                         "the centre of mass starts " + formatNumber(-h) +
                             " m below the floor; plausible: above it");
            }
            for (const GeomDescription *g : contacts) {
                const BodyDescription &b = m_model.bodies[*bodyIndex(g->bodyID)];
                const double h = lowestHeight(*g, b, plane.plane);
                if (h < -m_limits.floorDepth)
                    warn(kBelowFloor, g->location, "GEOM", g->id, "",
                         "the geom starts " + formatNumber(-h) +
                             " m into the floor; plausible: at most " +
                             formatNumber(m_limits.floorDepth) + " m (--floor-depth)");
            }
        }
    }

    void undrivenMuscles()
    {
        if (!wanted(kUndrivenMuscles) || m_model.muscles.empty())
            return;
        std::vector<std::string> driven;
        for (const DriverDescription &d : m_model.drivers) {
            if (!d.targetIsController) {
                driven.push_back(d.targetID);
                continue;
            }
            for (const ControllerDescription &c : m_model.controllers)
                if (c.id == d.targetID)
                    driven.push_back(c.muscleID);
        }
        std::vector<const MuscleDescription *> undriven;
        for (const MuscleDescription &m : m_model.muscles)
            if (std::find(driven.begin(), driven.end(), m.id) == driven.end())
                undriven.push_back(&m);
        if (undriven.empty())
            return;
        std::string ids;
        for (size_t i = 0; i < undriven.size() && i < 3; ++i)
            ids += (i ? ", " : "") + undriven[i]->id;
        if (undriven.size() > 3)
            ids += " and " + std::to_string(undriven.size() - 3) + " more";
        Diagnostic d{Severity::Note,
                     undriven.front()->location,
                     "MUSCLE",
                     undriven.front()->id,
                     "",
                     std::to_string(undriven.size()) + " of the " +
                         std::to_string(m_model.muscles.size()) +
                         " muscles have no DRIVER (directly or through a CONTROLLER) and make "
                         "no force, as in GaitSym 2014: " +
                         ids,
                     kUndrivenMuscles};
        m_out.add(std::move(d));
    }

private:
    const ModelDescription &m_model;
    const PlausibilityLimits &m_limits;
    std::vector<std::string> m_ignored;
    DiagnosticList &m_out;
    std::vector<std::optional<TriangleMesh>> m_meshes;
    std::vector<Extent> m_extents;
};

} // namespace

const std::vector<std::string> &plausibilityCheckNames()
{
    static const std::vector<std::string> names = {
        kHingeNoStops,  kImplausibleDensity, kInertiaVsMesh, kAnchorFar,       kAttachmentFar,
        kOutsideBounds, kNoContacts,         kBelowFloor,    kUndrivenMuscles};
    return names;
}

bool isPlausibilityCheckName(const std::string &name)
{
    const auto &names = plausibilityCheckNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<std::string> checkNameList(const std::string &text, std::string &unknown)
{
    std::string list = text;
    std::replace(list.begin(), list.end(), ',', ' ');
    std::vector<std::string> names;
    unknown.clear();
    for (const std::string &name : tokenize(list)) {
        if (!isPlausibilityCheckName(name)) {
            if (unknown.empty())
                unknown = name;
        } else if (std::find(names.begin(), names.end(), name) == names.end()) {
            names.push_back(name);
        }
    }
    return names;
}

std::string checkNamesText()
{
    std::string text;
    for (const auto &n : plausibilityCheckNames())
        text += (text.empty() ? "" : ", ") + n;
    return text;
}

void checkPlausibility(const ModelDescription &model, const PlausibilityLimits &limits,
                       const PlausibilityInputs &inputs, DiagnosticList &out)
{
    Checker checker(model, limits, inputs.ignored, out);
    if (checker.wanted(kInertiaVsMesh) || checker.wanted(kAnchorFar) ||
        checker.wanted(kAttachmentFar))
        checker.readMeshes(inputs);
    checker.computeExtents();
    checker.hingeStops();
    checker.density();
    checker.inertiaAgainstMesh();
    checker.anchors();
    checker.attachments();
    checker.bounds();
    checker.floor();
    checker.undrivenMuscles();
}

} // namespace gaitsym
