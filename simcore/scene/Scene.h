// SPDX-License-Identifier: GPL-3.0-or-later
// Scene: a plain snapshot of everything drawable in a model at one instant. Filled by
// SceneBuilder from a Simulation, drawn by the renderer; it knows nothing of ODE or OpenGL.
#pragma once

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gaitsym::scene {

struct Pose {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

    Eigen::Vector3d toWorld(const Eigen::Vector3d &local) const
    {
        return position + orientation * local;
    }
};

// Triangles in a body's frame with the BODY's Scale, Offset and Clockwise applied; wound
// anticlockwise seen from the front. Shared by every snapshot of the same model.
struct Mesh {
    std::string file; // the resolved path, for messages
    std::vector<Eigen::Vector3f> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    Eigen::AlignedBox3d bounds;
};

struct Body {
    std::string id;
    Pose pose;
    std::shared_ptr<const Mesh> mesh; // null: draw a box of placeholderSize
    bool twoSided = false;            // BadMesh
    double vertexSphereRadius = 0;    // > 0: each vertex as a sphere (VerticesAsSpheresRadius)
    // Full edge lengths of the box with the body's mass and principal moments of inertia.
    Eigen::Vector3d placeholderSize = Eigen::Vector3d::Constant(0.1);
};

enum class GeomShape { Sphere, Capsule, Box };

struct Geom {
    std::string id;
    GeomShape shape = GeomShape::Sphere;
    Pose pose;                                      // the capsule's axis is local Z
    double radius = 0;                              // sphere, capsule
    double length = 0;                              // capsule, between the cap centres
    Eigen::Vector3d size = Eigen::Vector3d::Zero(); // box edge lengths
};

struct WrapCylinder {
    Pose pose; // axis along local Z
    double radius = 0;
};

struct Muscle {
    std::string id;
    std::vector<Eigen::Vector3d> path; // world polyline: attachments, via points, wrap arcs
    std::vector<WrapCylinder> cylinders;
    double activation = 0;
    double tension = 0;
    // Force arrows at the two ends, pointing along the path (tension × direction).
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> endForces;
};

enum class JointShape { Hinge, Ball, Universal, Slider, None };

struct Joint {
    std::string id;
    JointShape shape = JointShape::None;
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis1 = Eigen::Vector3d::UnitX(), axis2 = Eigen::Vector3d::UnitY();
    Eigen::Vector3d end1 = Eigen::Vector3d::Zero(), end2 = Eigen::Vector3d::Zero(); // slider bar
};

struct Contact {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d force = Eigen::Vector3d::Zero(); // on the first body
};

enum class MarkerKind { Reporter, DataTarget, DataTargetCurrent, Marker };

struct Marker {
    std::string id;
    MarkerKind kind = MarkerKind::Reporter;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct Plane {
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // unit
    double offset = 0;                                 // normal · p = offset on the plane
};

struct Scene {
    double time = 0;
    bool yUp = false;
    std::vector<Body> bodies;
    std::vector<Geom> geoms;
    std::vector<Muscle> muscles;
    std::vector<Joint> joints;
    std::vector<Contact> contacts;
    std::vector<Marker> markers;
    std::vector<Plane> planes;
    std::string trackBodyId;                          // INTERFACE TrackBodyID
    std::optional<Eigen::Vector3d> trackBodyPosition; // its COM, when it exists
};

} // namespace gaitsym::scene
