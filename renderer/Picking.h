// Picking: the ray through a point of the camera's picture, and the nearest body surface it
// meets (each body's mesh as drawn, or its placeholder box). The desktop viewport's 3D cursor
// is put where Shift + click picks.
#pragma once

#include "Camera.h"
#include "RenderStyle.h"
#include "scene/Scene.h"

#include <Eigen/Geometry>

#include <limits>
#include <optional>
#include <string>

namespace gaitsym::render {

// Points origin + t direction for 0 ≤ t ≤ length (direction a unit vector).
struct Ray {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
    double length = std::numeric_limits<double>::infinity();
};

// The ray from the near clip plane to the far one through window point (x, y) of a
// width × height picture: x to the right and y down from the top-left corner, pixel centres
// at half integers (as Camera::project).
Ray pixelRay(const Camera &camera, double x, double y, int width, int height);

// Möller–Trumbore: the distance along the ray to triangle (a, b, c), met from either side.
std::optional<double> intersectTriangle(const Ray &ray, const Eigen::Vector3d &a,
                                        const Eigen::Vector3d &b, const Eigen::Vector3d &c);
// The nearest of a mesh's triangles, the ray given in the mesh's frame.
std::optional<double> intersectMesh(const Ray &ray, const scene::Mesh &mesh);
// A box of these edge lengths centred on the origin along the axes (slabs); from inside, the
// face the ray leaves by.
std::optional<double> intersectBox(const Ray &ray, const Eigen::Vector3d &size);

struct Pick {
    size_t bodyIndex = 0; // in scene.bodies
    std::string bodyId;
    Eigen::Vector3d world = Eigen::Vector3d::Zero(); // the point hit
    Eigen::Vector3d local = Eigen::Vector3d::Zero(); // the same in the body's frame
    double distance = 0;                             // along the ray
};

// The nearest body the ray meets, as the style draws them: nothing when bodies are hidden; the
// placeholder box when a body has no mesh or meshes are hidden (a body drawn as vertex spheres
// is picked on its mesh's triangles).
std::optional<Pick> pickBody(const scene::Scene &scene, const Ray &ray, const RenderStyle &style);

} // namespace gaitsym::render
