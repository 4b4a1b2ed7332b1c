// SPDX-License-Identifier: GPL-3.0-or-later
// Posing: forward kinematics down a model's joint tree from the start pose. Each joint's anchor
// and axes are taken as the description gives them (world coordinates at the start pose), so a
// child's motion is a rotation about its joint's anchor (or a slide along its axis) composed
// after its parent's motion. The signs follow ODE's: a hinge's angle grows as Body1 turns
// about the axis relative to Body2, and a slider's distance as Body1 moves along the axis.
#include "Posing.h"

#include "Simulation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>

namespace gaitsym {

Displacement Displacement::after(const Displacement &first) const
{
    if (identity)
        return first;
    if (first.identity)
        return *this;
    Displacement d;
    d.identity = false;
    d.rotation = (rotation * first.rotation).normalized();
    d.translation = rotation * first.translation + translation;
    return d;
}

Displacement Displacement::inverse() const
{
    if (identity)
        return *this;
    Displacement d;
    d.identity = false;
    d.rotation = rotation.conjugate();
    d.translation = -(d.rotation * translation);
    return d;
}

namespace {

// Whether a joint holds its two bodies together, and so makes an edge of the tree.
bool holdsBodies(JointType type)
{
    return type == JointType::Hinge || type == JointType::Slider || type == JointType::Ball ||
           type == JointType::Universal || type == JointType::Fixed;
}

std::string worldName(const std::string &id)
{
    return id.empty() ? std::string("World") : id;
}

// A rotation about a point: x -> rotation (x - anchor) + anchor.
Displacement rotationAbout(const Eigen::Quaterniond &rotation, const Eigen::Vector3d &anchor)
{
    Displacement d;
    d.identity = false;
    d.rotation = rotation;
    d.translation = anchor - rotation * anchor;
    return d;
}

// The range of an angle: the stops, where they stop something (GaitSym 2014 leaves a hinge
// unlimited where a stop is beyond ±π from the start), else ±π; widened to hold the start.
void angleRange(PoseCoordinate &c, double lo, double hi)
{
    c.lo = std::isfinite(lo) && lo - c.start >= -M_PI ? lo : -M_PI;
    c.hi = std::isfinite(hi) && hi - c.start <= M_PI ? hi : M_PI;
    c.lo = std::min(c.lo, c.start);
    c.hi = std::max(c.hi, c.start);
}

} // namespace

PoseModel::PoseModel(const ModelDescription &model) : m_model(model)
{
    const auto &joints = m_model.joints;
    bool world = false;
    for (const auto &j : joints)
        if (holdsBodies(j.type) && (j.body1ID.empty() || j.body2ID.empty()))
            world = true;
    if (world)
        m_root = "World";
    else if (m_model.findBody(m_model.global.distanceTravelledBodyID))
        m_root = m_model.global.distanceTravelledBodyID;
    else if (!m_model.bodies.empty())
        m_root = m_model.bodies.front().id;
    if (m_root.empty())
        return;

    for (const auto &j : joints)
        if (!holdsBodies(j.type))
            m_notPosed.push_back("JOINT " + j.id + " (" + j.typeName +
                                 ") does not hold its bodies together: left as it is");

    // Breadth first from the root, each body's joints in file order.
    const std::string rootKey = m_root == "World" ? std::string() : m_root;
    std::set<std::string> reached{rootKey};
    std::set<size_t> used;
    std::deque<std::string> queue{rootKey};
    while (!queue.empty()) {
        const std::string body = queue.front();
        queue.pop_front();
        for (size_t i = 0; i < joints.size(); ++i) {
            const JointDescription &j = joints[i];
            if (!holdsBodies(j.type) || used.count(i) || (j.body1ID != body && j.body2ID != body))
                continue;
            used.insert(i);
            const bool childIsBody2 = j.body1ID == body;
            const std::string &child = childIsBody2 ? j.body2ID : j.body1ID;
            if (reached.count(child)) {
                m_notPosed.push_back("JOINT " + j.id + " closes a loop: " + worldName(child) +
                                     " follows another joint, and this one is left as it is");
                continue;
            }
            reached.insert(child);
            queue.push_back(child);
            Edge e{i, body, child, childIsBody2, m_coordinates.size(), 0};
            auto add = [&](int index, bool linear, double start, double lo, double hi,
                           const std::string &label) {
                PoseCoordinate c;
                c.jointID = j.id;
                c.type = j.type;
                c.index = index;
                c.linear = linear;
                c.start = start;
                if (linear) {
                    c.lo = std::isfinite(lo) ? std::min(lo, start) : start - 1;
                    c.hi = std::isfinite(hi) ? std::max(hi, start) : start + 1;
                } else {
                    angleRange(c, lo, hi);
                }
                c.label = label;
                m_coordinates.push_back(c);
                ++e.coordinateCount;
            };
            switch (j.type) {
            case JointType::Hinge:
                add(0, false, j.startReference, j.loStop, j.hiStop, j.id);
                break;
            case JointType::Slider:
                add(0, true, j.startReference, j.loStop, j.hiStop, j.id);
                break;
            case JointType::Ball:
                for (int k = 0; k < 3; ++k)
                    add(k, false, 0, j.axisMode != BallAxisMode::None ? j.ballLo[k] : -kInfinity,
                        j.axisMode != BallAxisMode::None ? j.ballHi[k] : kInfinity,
                        j.id + " " + std::to_string(k + 1));
                break;
            case JointType::Universal:
                for (int k = 0; k < 2; ++k)
                    add(k, false, 0, -kInfinity, kInfinity, j.id + " " + std::to_string(k + 1));
                break;
            default:
                break;
            }
            m_edges.push_back(e);
        }
    }
    for (const auto &b : m_model.bodies)
        if (!reached.count(b.id))
            m_unreachable.push_back(b.id);
}

std::vector<double> PoseModel::startValues() const
{
    std::vector<double> values;
    for (const auto &c : m_coordinates)
        values.push_back(c.start);
    return values;
}

Displacement PoseModel::jointMotion(const Edge &edge, const std::vector<double> &values) const
{
    const JointDescription &j = m_model.joints[edge.joint];
    auto value = [&](size_t k) {
        const PoseCoordinate &c = m_coordinates[edge.firstCoordinate + k];
        const double v =
            k + edge.firstCoordinate < values.size() ? values[edge.firstCoordinate + k] : c.start;
        return std::clamp(v, c.lo, c.hi);
    };
    auto unchanged = [&](size_t k) {
        return value(k) == m_coordinates[edge.firstCoordinate + k].start;
    };
    // Body1's motion relative to Body2 for hinges and sliders (ODE's sign), Body2's relative to
    // Body1 for balls and universals; the child's is that or its inverse.
    const double towardChild = edge.childIsBody2 ? -1 : 1;
    switch (j.type) {
    case JointType::Hinge: {
        if (unchanged(0))
            return {};
        const double turn = towardChild * (value(0) - m_coordinates[edge.firstCoordinate].start);
        return rotationAbout(Eigen::Quaterniond(Eigen::AngleAxisd(turn, j.axis)), j.anchor);
    }
    case JointType::Slider: {
        if (unchanged(0))
            return {};
        Displacement d;
        d.identity = false;
        d.translation =
            towardChild * (value(0) - m_coordinates[edge.firstCoordinate].start) * j.axis;
        return d;
    }
    case JointType::Ball:
    case JointType::Universal: {
        const size_t n = edge.coordinateCount;
        bool still = true;
        for (size_t k = 0; k < n; ++k)
            still = still && unchanged(k);
        if (still)
            return {};
        Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitZ()};
        if (j.type == JointType::Universal) {
            axes[0] = j.axis;
            axes[1] = j.axis2;
        } else if (j.axisMode != BallAxisMode::None) {
            for (int k = 0; k < 3; ++k)
                axes[k] = j.ballAxes[k];
        }
        Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
        for (size_t k = 0; k < n; ++k)
            q = q * Eigen::Quaterniond(Eigen::AngleAxisd(value(k), axes[k].normalized()));
        q.normalize();
        return rotationAbout(edge.childIsBody2 ? q : q.conjugate(), j.anchor);
    }
    default:
        return {};
    }
}

std::map<std::string, Displacement>
PoseModel::displacements(const std::vector<double> &values) const
{
    std::map<std::string, Displacement> motion;
    for (const auto &b : m_model.bodies)
        motion[b.id] = Displacement();
    for (const Edge &e : m_edges) {
        const Displacement parent = e.parent.empty() ? Displacement() : motion[e.parent];
        motion[e.child] = parent.after(jointMotion(e, values));
    }
    return motion;
}

std::map<std::string, BodyPose> PoseModel::poses(const std::vector<double> &values) const
{
    std::map<std::string, BodyPose> result;
    const auto motion = displacements(values);
    for (const auto &b : m_model.bodies)
        result[b.id] = motion.at(b.id).pose({b.position, b.orientation});
    return result;
}

void setBodyPoses(Simulation &simulation, const std::map<std::string, BodyPose> &poses)
{
    for (const auto &[id, pose] : poses) {
        Body *body = simulation.findBody(id);
        if (!body)
            continue;
        const Eigen::Quaterniond q = pose.orientation.normalized();
        const dQuaternion odeQ = {q.w(), q.x(), q.y(), q.z()};
        dBodySetPosition(body->odeBody(), pose.position.x(), pose.position.y(), pose.position.z());
        dBodySetQuaternion(body->odeBody(), odeQ);
    }
    for (const auto &m : simulation.muscles())
        m->strap().updatePath();
}

} // namespace gaitsym
