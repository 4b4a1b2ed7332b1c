// SPDX-License-Identifier: GPL-3.0-or-later
// Picking: rays through the picture and their hits on the bodies' meshes and boxes, the geoms'
// shapes, and near the muscles' paths and the markers.
#include "Picking.h"

#include <algorithm>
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

std::optional<double> intersectSphere(const Ray &ray, const Eigen::Vector3d &centre, double radius)
{
    // |o + t d − c|² = r² with |d| = 1: t² + 2 b t + c = 0.
    const Eigen::Vector3d oc = ray.origin - centre;
    const double b = oc.dot(ray.direction), c = oc.squaredNorm() - radius * radius;
    const double discriminant = b * b - c;
    if (discriminant < 0)
        return std::nullopt;
    const double root = std::sqrt(discriminant);
    const double t = -b - root >= 0 ? -b - root : -b + root;
    if (t < 0 || t > ray.length)
        return std::nullopt;
    return t;
}

std::optional<double> intersectCapsule(const Ray &ray, const Eigen::Vector3d &a,
                                       const Eigen::Vector3d &b, double radius)
{
    // The nearest of the side (the infinite cylinder between the end planes) and the two caps.
    std::optional<double> nearest;
    auto consider = [&](std::optional<double> t) {
        if (t && (!nearest || *t < *nearest))
            nearest = t;
    };
    consider(intersectSphere(ray, a, radius));
    consider(intersectSphere(ray, b, radius));
    const Eigen::Vector3d axis = b - a;
    const double axisLength2 = axis.squaredNorm();
    if (axisLength2 > 0) {
        // The components across the axis: |oPerp + t dPerp|² = r².
        const Eigen::Vector3d oa = ray.origin - a;
        const Eigen::Vector3d dPerp = ray.direction - ray.direction.dot(axis) / axisLength2 * axis;
        const Eigen::Vector3d oPerp = oa - oa.dot(axis) / axisLength2 * axis;
        const double qa = dPerp.squaredNorm(), qb = oPerp.dot(dPerp),
                     qc = oPerp.squaredNorm() - radius * radius;
        const double discriminant = qb * qb - qa * qc;
        if (qa > 0 && discriminant >= 0) {
            const double root = std::sqrt(discriminant);
            for (const double t : {(-qb - root) / qa, (-qb + root) / qa}) {
                const double along = (oa + t * ray.direction).dot(axis) / axisLength2;
                if (t >= 0 && t <= ray.length && along >= 0 && along <= 1) {
                    consider(t);
                    break;
                }
            }
        }
    }
    return nearest;
}

Approach closestApproach(const Ray &ray, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    // Minimise |w + t d − s e|² (w = o − a, e = b − a, |d| = 1) over the ray's t and the
    // segment's s, clamping each to its range (Ericson, "Real-Time Collision Detection", 5.1.9).
    const Eigen::Vector3d e = b - a, w = ray.origin - a;
    const double de = ray.direction.dot(e), ee = e.squaredNorm(), dw = ray.direction.dot(w),
                 ew = e.dot(w);
    auto alongRay = [&](double t) { return std::clamp(t, 0.0, ray.length); };
    Approach out;
    if (ee <= 0) {
        out.t = alongRay(-dw);
    } else {
        const double denominator = ee - de * de; // |d|² |e|² − (d·e)², zero when parallel
        out.t = denominator > 1e-12 * ee ? alongRay((de * ew - ee * dw) / denominator) : 0;
        out.s = (ew + out.t * de) / ee;
        if (out.s < 0) {
            out.s = 0;
            out.t = alongRay(-dw);
        } else if (out.s > 1) {
            out.s = 1;
            out.t = alongRay(de - dw);
        }
    }
    out.gap = (ray.origin + out.t * ray.direction - (a + out.s * e)).norm();
    return out;
}

std::optional<Pick> pickBody(const scene::Scene &scene, const Ray &ray, const RenderStyle &style)
{
    std::optional<Pick> nearest;
    if (!style.showBodies)
        return nearest;
    for (size_t i = 0; i < scene.bodies.size(); ++i) {
        const scene::Body &body = scene.bodies[i];
        if (style.isHidden(ElementKind::Body, body.id))
            continue;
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

std::optional<ElementPick> pickElement(const scene::Scene &scene, const Ray &ray,
                                       const RenderStyle &style, double slackPerMetre)
{
    std::optional<ElementPick> nearest;
    auto consider = [&](ElementKind kind, const std::string &id, std::optional<double> t) {
        if (!t || (nearest && *t >= nearest->distance))
            return;
        nearest = ElementPick{{kind, id}, ray.origin + *t * ray.direction, *t};
    };
    // A thin thing of drawn radius r around segment [a, b]: met within r and the slack.
    auto near = [&](const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                    double radius) -> std::optional<double> {
        const Approach approach = closestApproach(ray, a, b);
        if (approach.gap > radius + slackPerMetre * approach.t)
            return std::nullopt;
        return approach.t;
    };

    if (const auto body = pickBody(scene, ray, style))
        consider(ElementKind::Body, body->bodyId, body->distance);
    if (style.showGeoms)
        for (const scene::Geom &geom : scene.geoms) {
            if (style.isHidden(ElementKind::Geom, geom.id))
                continue;
            switch (geom.shape) {
            case scene::GeomShape::Sphere:
                consider(ElementKind::Geom, geom.id,
                         intersectSphere(ray, geom.pose.position, geom.radius));
                break;
            case scene::GeomShape::Capsule: {
                const Eigen::Vector3d half =
                    0.5 * geom.length * (geom.pose.orientation * Eigen::Vector3d::UnitZ());
                consider(ElementKind::Geom, geom.id,
                         intersectCapsule(ray, geom.pose.position - half, geom.pose.position + half,
                                          geom.radius));
                break;
            }
            case scene::GeomShape::Box: {
                const Eigen::Quaterniond toGeom = geom.pose.orientation.conjugate();
                Ray local = ray;
                local.origin = toGeom * (ray.origin - geom.pose.position);
                local.direction = toGeom * ray.direction;
                consider(ElementKind::Geom, geom.id, intersectBox(local, geom.size));
                break;
            }
            }
        }
    if (style.showMuscles)
        for (const scene::Muscle &muscle : scene.muscles) {
            if (style.isHidden(ElementKind::Muscle, muscle.id))
                continue;
            for (size_t i = 0; i + 1 < muscle.path.size(); ++i)
                consider(ElementKind::Muscle, muscle.id,
                         near(muscle.path[i], muscle.path[i + 1], style.strapRadius));
        }
    if (style.showReporters)
        for (const scene::Marker &marker : scene.markers) {
            const ElementKind kind = elementKind(marker.kind);
            if (style.isHidden(kind, marker.id))
                continue;
            const double radius =
                kind == ElementKind::DataTarget ? style.dataTargetRadius : style.reporterRadius;
            consider(kind, marker.id, near(marker.position, marker.position, radius));
        }
    return nearest;
}

} // namespace gaitsym::render
