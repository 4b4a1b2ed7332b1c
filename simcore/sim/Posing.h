// SPDX-License-Identifier: GPL-3.0-or-later
// Posing: a model's bodies moved by its joints' degrees of freedom, without simulating. The
// joints form a tree from a fixed root (the world, when a joint holds a body to it, else
// GLOBAL DistanceTravelledBodyID's body); a value per degree of freedom (a hinge's angle, a
// slider's distance, a ball's or universal's angles) turns or slides each child about its
// joint as the joint stood at the start pose, and the bodies below it follow.
#pragma once

#include "config/ModelDescription.h"

#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

namespace gaitsym {

class Simulation;

// A body's place: its centre of mass and orientation in world coordinates.
struct BodyPose {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// A rigid motion of world space: x -> rotation x + translation.
struct Displacement {
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    bool identity = true; // exactly no motion (no arithmetic was done)

    Eigen::Vector3d point(const Eigen::Vector3d &p) const
    {
        return identity ? p : Eigen::Vector3d(rotation * p + translation);
    }
    Eigen::Vector3d direction(const Eigen::Vector3d &v) const
    {
        return identity ? v : Eigen::Vector3d(rotation * v);
    }
    Eigen::Quaterniond orientation(const Eigen::Quaterniond &q) const
    {
        return identity ? q : (rotation * q).normalized();
    }
    BodyPose pose(const BodyPose &start) const
    {
        return {point(start.position), orientation(start.orientation)};
    }
    // This motion after `first`.
    Displacement after(const Displacement &first) const;
    Displacement inverse() const;
};

// One degree of freedom of the joint tree.
struct PoseCoordinate {
    std::string jointID;
    JointType type = JointType::Hinge;
    int index = 0;       // which of the joint's coordinates (a ball has 3, a universal 2)
    bool linear = false; // a distance in metres (Slider); otherwise an angle in radians
    double start = 0; // its value at the start pose (StartAngleReference, StartDistanceReference)
    double lo = 0, hi = 0; // the joint's stops, or ±π for an angle without them (±1 m: a slider)
    std::string label;     // "Knee", "Hip 2 (about 0 0 1)"
};

class PoseModel {
public:
    explicit PoseModel(const ModelDescription &model);

    // "World" or the fixed body's ID; empty when the model has no body.
    const std::string &root() const { return m_root; }
    const std::vector<PoseCoordinate> &coordinates() const { return m_coordinates; }
    // Each coordinate's value at the start pose.
    std::vector<double> startValues() const;
    // Joints left alone: they close a loop of the tree, or do not hold a body in place
    // (AMotor, FloatingHinge), each with why.
    const std::vector<std::string> &notPosed() const { return m_notPosed; }
    // Bodies no joint of the tree reaches from the root: they stay where they start.
    const std::vector<std::string> &unreachable() const { return m_unreachable; }

    // Each body's motion from its start pose for these coordinate values (clamped to their
    // ranges), by body ID; bodies that do not move have identity displacements. `values` has
    // one value per coordinate.
    std::map<std::string, Displacement> displacements(const std::vector<double> &values) const;
    // The bodies' poses for these values.
    std::map<std::string, BodyPose> poses(const std::vector<double> &values) const;

    const ModelDescription &model() const { return m_model; }

private:
    struct Edge {
        size_t joint = 0;          // index into model.joints
        std::string parent, child; // "" for the world
        bool childIsBody2 = true;
        size_t firstCoordinate = 0, coordinateCount = 0;
    };
    // The motion the edge gives its child (relative to its parent, in start-pose world
    // coordinates) for the values.
    Displacement jointMotion(const Edge &edge, const std::vector<double> &values) const;

    ModelDescription m_model;
    std::string m_root;
    std::vector<Edge> m_edges; // parents before children
    std::vector<PoseCoordinate> m_coordinates;
    std::vector<std::string> m_notPosed, m_unreachable;
};

// Puts the simulation's bodies at these poses (by body ID; others stay) and recomputes every
// muscle's path, so that its scene shows the pose. Nothing is stepped; velocities are kept.
void setBodyPoses(Simulation &simulation, const std::map<std::string, BodyPose> &poses);

} // namespace gaitsym
