// Bounds: the world-space box of a scene's bodies and geoms.
#include "Bounds.h"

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

} // namespace gaitsym::render
