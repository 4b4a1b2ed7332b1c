// SPDX-License-Identifier: GPL-3.0-or-later
// Bounds: the world-space box of a scene's bodies and geoms, and the camera that frames it.
#include "Bounds.h"

#include <cmath>
#include <numbers>

namespace gaitsym::render {

namespace {

// The eight corners of a box of these edge lengths centred on the pose.
void extendByBox(Eigen::AlignedBox3d &box, const scene::Pose &pose, const Eigen::Vector3d &size)
{
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d corner(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
        box.extend(pose.toWorld(corner.cwiseProduct(size)));
    }
}

void extendBySphere(Eigen::AlignedBox3d &box, const Eigen::Vector3d &centre, double radius)
{
    box.extend(centre - Eigen::Vector3d::Constant(radius));
    box.extend(centre + Eigen::Vector3d::Constant(radius));
}

} // namespace

Eigen::AlignedBox3d sceneBounds(const scene::Scene &scene, const RenderStyle &style)
{
    Eigen::AlignedBox3d box;
    if (style.showBodies)
        for (const scene::Body &body : scene.bodies) {
            if (style.isHidden(ElementKind::Body, body.id))
                continue;
            if (body.mesh && style.showMeshes && !body.mesh->vertices.empty()) {
                const double sphere = body.vertexSphereRadius > 0 ? body.vertexSphereRadius : 0;
                for (const Eigen::Vector3f &v : body.mesh->vertices)
                    extendBySphere(box, body.pose.toWorld(v.cast<double>()), sphere);
            } else if (!body.mesh || !style.showMeshes) {
                extendByBox(box, body.pose, body.placeholderSize);
            }
        }
    if (style.showGeoms)
        for (const scene::Geom &geom : scene.geoms) {
            if (style.isHidden(ElementKind::Geom, geom.id))
                continue;
            switch (geom.shape) {
            case scene::GeomShape::Sphere:
                extendBySphere(box, geom.pose.position, geom.radius);
                break;
            case scene::GeomShape::Capsule: {
                // The two cap spheres hold the whole capsule.
                const Eigen::Vector3d half =
                    0.5 * geom.length * (geom.pose.orientation * Eigen::Vector3d::UnitZ());
                extendBySphere(box, geom.pose.position + half, geom.radius);
                extendBySphere(box, geom.pose.position - half, geom.radius);
                break;
            }
            case scene::GeomShape::Box:
                extendByBox(box, geom.pose, geom.size);
                break;
            }
        }
    return box;
}

double framingDistance(const Camera &camera, const Eigen::AlignedBox3d &box, double aspect,
                       double fill)
{
    if (box.isEmpty())
        return camera.distance;
    // The camera's axes as view() makes them: towards the eye, right and up.
    Camera unit = camera;
    unit.distance = 1;
    const Eigen::Vector3d towardsEye = (unit.eye() - unit.target).normalized();
    const Eigen::Vector3d right = (-towardsEye).cross(unit.up()).normalized();
    const Eigen::Vector3d up = right.cross(-towardsEye);
    // A corner at depth D − r·e from the eye projects inside the limit when its offsets across
    // and up are no more than that depth times tan(fov / 2)·fill (times the aspect across).
    const double t = std::tan(camera.fieldOfViewDegrees * std::numbers::pi / 360) * fill;
    double distance = 0;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d r = box.corner(Eigen::AlignedBox3d::CornerType(i)) - camera.target;
        const double along = r.dot(towardsEye);
        distance = std::max({distance, along + std::abs(r.dot(up)) / t,
                             along + std::abs(r.dot(right)) / (t * aspect)});
    }
    return distance;
}

void frameBox(Camera &camera, const Eigen::AlignedBox3d &box, double aspect, double fill)
{
    if (box.isEmpty())
        return;
    camera.target = box.center();
    // A box of no size (one point) is framed as a 0.1 m cube.
    Eigen::AlignedBox3d framed = box;
    if (box.sizes().maxCoeff() < 1e-9)
        framed.extend(box.center() + Eigen::Vector3d::Constant(0.05))
            .extend(box.center() - Eigen::Vector3d::Constant(0.05));
    camera.distance = framingDistance(camera, framed, aspect, fill);
    // The nearest corner is at least half the box's diagonal nearer than the target.
    const double nearest = camera.distance - 0.5 * framed.diagonal().norm();
    camera.nearClip = std::max(std::min(camera.distance / 100, 0.5 * nearest), 1e-4);
    camera.farClip = camera.distance * 100;
}

} // namespace gaitsym::render
