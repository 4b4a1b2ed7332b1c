// Picking: rays through the picture and their hits on the bodies' meshes and boxes.
#include "Picking.h"

#include <cmath>

namespace gaitsym::render {

Ray pixelRay(const Camera &camera, double x, double y, int width, int height)
{
    // Window point to normalised device coordinates, then back through the projection and
    // the view to the near (z = −1) and far (z = 1) planes.
    const double ndcX = 2 * x / width - 1, ndcY = 1 - 2 * y / height;
    const Eigen::Matrix4d inverse =
        (camera.projection(double(width) / height) * camera.view()).inverse();
    auto unproject = [&](double ndcZ) {
        const Eigen::Vector4d p = inverse * Eigen::Vector4d(ndcX, ndcY, ndcZ, 1);
        return Eigen::Vector3d(p.head<3>() / p.w());
    };
    const Eigen::Vector3d nearPoint = unproject(-1), farPoint = unproject(1);
    Ray ray;
    ray.origin = nearPoint;
    ray.length = (farPoint - nearPoint).norm();
    ray.direction = (farPoint - nearPoint) / ray.length;
    return ray;
}

std::optional<double> intersectTriangle(const Ray &ray, const Eigen::Vector3d &a,
                                        const Eigen::Vector3d &b, const Eigen::Vector3d &c)
{
    // Möller & Trumbore (1997), "Fast, minimum storage ray-triangle intersection": solve
    // origin + t d = a + u (b − a) + v (c − a) by Cramer's rule with triple products.
    const Eigen::Vector3d edge1 = b - a, edge2 = c - a;
    const Eigen::Vector3d p = ray.direction.cross(edge2);
    const double determinant = edge1.dot(p);
    if (std::abs(determinant) <= 1e-14 * edge1.norm() * edge2.norm())
        return std::nullopt; // parallel to the plane, or a degenerate triangle
    const double inverse = 1 / determinant;
    const Eigen::Vector3d s = ray.origin - a;
    const double u = s.dot(p) * inverse;
    if (u < 0 || u > 1)
        return std::nullopt;
    const Eigen::Vector3d q = s.cross(edge1);
    const double v = ray.direction.dot(q) * inverse;
    if (v < 0 || u + v > 1)
        return std::nullopt;
    const double t = edge2.dot(q) * inverse;
    if (t < 0 || t > ray.length)
        return std::nullopt;
    return t;
}

std::optional<double> intersectMesh(const Ray &ray, const scene::Mesh &mesh)
{
    std::optional<double> nearest;
    for (const auto &triangle : mesh.triangles) {
        const auto t = intersectTriangle(ray, mesh.vertices[triangle[0]].cast<double>(),
                                         mesh.vertices[triangle[1]].cast<double>(),
                                         mesh.vertices[triangle[2]].cast<double>());
        if (t && (!nearest || *t < *nearest))
            nearest = t;
    }
    return nearest;
}

std::optional<double> intersectBox(const Ray &ray, const Eigen::Vector3d &size)
{
    double enter = -std::numeric_limits<double>::infinity();
    double leave = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
        const double half = size[i] / 2, o = ray.origin[i], d = ray.direction[i];
        if (d == 0) {
            if (std::abs(o) > half)
                return std::nullopt;
            continue;
        }
        const double t1 = (-half - o) / d, t2 = (half - o) / d;
        enter = std::max(enter, std::min(t1, t2));
        leave = std::min(leave, std::max(t1, t2));
    }
    if (leave < enter || leave < 0)
        return std::nullopt;
    const double t = enter >= 0 ? enter : leave;
    if (t > ray.length)
        return std::nullopt;
    return t;
}

std::optional<Pick> pickBody(const scene::Scene &scene, const Ray &ray, const RenderStyle &style)
{
    std::optional<Pick> nearest;
    if (!style.showBodies)
        return nearest;
    for (size_t i = 0; i < scene.bodies.size(); ++i) {
        const scene::Body &body = scene.bodies[i];
        // The ray in the body's frame: a rotation keeps distances along it.
        const Eigen::Quaterniond toBody = body.pose.orientation.conjugate();
        Ray local = ray;
        local.origin = toBody * (ray.origin - body.pose.position);
        local.direction = toBody * ray.direction;
        const std::optional<double> t = body.mesh && style.showMeshes
                                            ? intersectMesh(local, *body.mesh)
                                            : intersectBox(local, body.placeholderSize);
        if (!t || (nearest && *t >= nearest->distance))
            continue;
        Pick pick;
        pick.bodyIndex = i;
        pick.bodyId = body.id;
        pick.distance = *t;
        pick.world = ray.origin + *t * ray.direction;
        pick.local = local.origin + *t * local.direction;
        nearest = pick;
    }
    return nearest;
}

} // namespace gaitsym::render
