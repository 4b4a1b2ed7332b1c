// SPDX-License-Identifier: GPL-3.0-or-later
// Picking: the ray through a point of the camera's picture, and the nearest body surface it
// meets (each body's mesh as drawn, or its placeholder box), or the nearest body, geom, muscle
// or marker. The desktop viewport's 3D cursor is put where Shift + click picks a body; a plain
// click selects the element it picks.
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

// A sphere; from inside, where the ray leaves it.
std::optional<double> intersectSphere(const Ray &ray, const Eigen::Vector3d &centre, double radius);
// The capsule of this radius around segment [a, b] (a cylinder with hemispherical caps), met
// from outside.
std::optional<double> intersectCapsule(const Ray &ray, const Eigen::Vector3d &a,
                                       const Eigen::Vector3d &b, double radius);

// Where the ray (0 ≤ t ≤ length) passes nearest segment [a, b] (a + s (b − a), 0 ≤ s ≤ 1),
// and how far apart the two points are.
struct Approach {
    double t = 0, s = 0, gap = 0;
};
Approach closestApproach(const Ray &ray, const Eigen::Vector3d &a, const Eigen::Vector3d &b);

struct Pick {
    size_t bodyIndex = 0; // in scene.bodies
    std::string bodyId;
    Eigen::Vector3d world = Eigen::Vector3d::Zero(); // the point hit
    Eigen::Vector3d local = Eigen::Vector3d::Zero(); // the same in the body's frame
    double distance = 0;                             // along the ray
};

// The nearest body the ray meets, as the style draws them: nothing when bodies are hidden (and
// never one of the style's hidden elements); the
// placeholder box when a body has no mesh or meshes are hidden (a body drawn as vertex spheres
// is picked on its mesh's triangles).
std::optional<Pick> pickBody(const scene::Scene &scene, const Ray &ray, const RenderStyle &style);

struct ElementPick {
    ElementKey element;
    // The point hit: on the surface of a body or geom; for a muscle or a marker, the ray's
    // point nearest it.
    Eigen::Vector3d world = Eigen::Vector3d::Zero();
    double distance = 0; // along the ray
};

// The nearest body (as pickBody), geom (its sphere, capsule or box), muscle (its path's
// segments) or marker (reporters, MARKERs, data targets' points) the ray meets, as the style
// draws them: its show flags and hidden elements are respected. Muscles and markers are thin:
// one is met where the ray passes within its drawn radius plus `slackPerMetre` × the distance
// along the ray (a few pixels' worth, for a click), at the ray's point nearest it.
std::optional<ElementPick> pickElement(const scene::Scene &scene, const Ray &ray,
                                       const RenderStyle &style, double slackPerMetre = 0);

} // namespace gaitsym::render
