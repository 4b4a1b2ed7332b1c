// SPDX-License-Identifier: GPL-3.0-or-later
// Joint: the base of every JOINT type: the ODE joint, its feedback and its dump.
#pragma once

#include "config/ModelDescription.h"
#include "model/Body.h"

#include <ode/ode.h>

#include <memory>
#include <optional>
#include <string>

namespace gaitsym {

class Joint {
public:
    Joint(const JointDescription &description, Body *body1, Body *body2);
    virtual ~Joint();
    Joint(const Joint &) = delete;
    Joint &operator=(const Joint &) = delete;

    const std::string &id() const { return m_description.id; }
    const JointDescription &description() const { return m_description; }
    JointType type() const { return m_description.type; }
    Body *body1() const { return m_body1; }
    Body *body2() const { return m_body2; }
    dJointID odeJoint() const { return m_joint; }

    // Called once per step before the world step (GaitSym 2014's Joint::Update).
    virtual void update(double /*time*/) {}
    // Told when the joint's dump is turned on, for values that are only computed for output.
    void setDumped(bool on) { m_dumped = on; }
    // A reason to abort the run (stop torque limits), checked after the step.
    virtual std::optional<std::string> abortReason() const { return std::nullopt; }

    virtual std::string dumpHeader() const = 0;
    virtual void dumpRow(std::string &row, double time) const = 0;

    // Force and torque the joint applies to each body (the 12 feedback columns).
    static const char *feedbackHeader();
    void appendFeedback(std::string &row) const;
    const dJointFeedback &feedback() const { return m_feedback; }

protected:
    // Attaches the ODE joint to the two bodies (World is 0) and turns feedback on.
    void attach(dJointID joint);
    // Sets an anchor with setAnchor(x, y, z). When the description gives Body2's anchor point
    // separately, Body2 is moved for the call so that its local anchor is that point: a joint
    // reloaded from a model state keeps the separation it had, and its error correction
    // continues instead of starting afresh.
    template <typename SetAnchor> void setAnchor(SetAnchor setAnchor)
    {
        const Eigen::Vector3d &a = m_description.anchor;
        if (!m_description.anchor2 || !m_body2) {
            setAnchor(m_joint, a.x(), a.y(), a.z());
            return;
        }
        dBodyID b2 = m_body2->odeBody();
        const dReal *p = dBodyGetPosition(b2);
        const Eigen::Vector3d saved(p[0], p[1], p[2]);
        const Eigen::Vector3d shifted = saved + (a - *m_description.anchor2);
        dBodySetPosition(b2, shifted.x(), shifted.y(), shifted.z());
        setAnchor(m_joint, a.x(), a.y(), a.z());
        dBodySetPosition(b2, saved.x(), saved.y(), saved.z());
    }

    JointDescription m_description;
    Body *m_body1;
    Body *m_body2;
    dJointID m_joint = nullptr;
    dJointFeedback m_feedback{};
    bool m_dumped = false;
};

// Builds the joint object for a description. Bodies are null for World.
std::unique_ptr<Joint> createJoint(const JointDescription &description, Body *body1, Body *body2,
                                   dWorldID world);

// An ODE angular motor in user mode whose angles we compute each step from the bodies' relative
// rotation since the start (stock ODE does not compute user-mode angles). dθ/dt = (ω1 − ω2)·axis,
// the convention of ODE's own angular limits. Used for AMotor, FloatingHinge and UserEuler balls.
class AngularMotor {
public:
    // worldAxes holds three axes; the first axisCount are motor axes.
    AngularMotor(dWorldID world, Body *body1, Body *body2, int axisCount,
                 const Eigen::Vector3d *worldAxes);
    ~AngularMotor();
    dJointID odeJoint() const { return m_joint; }
    void setParameter(int axis, int parameter, double value);
    // Sets a two-sided stop range on one axis in our sign convention.
    void setStops(int axis, double lo, double hi);
    void setVelocity(int axis, double velocity, double maxTorque);
    // The rotation since the start as a rotation vector in world axes (small-angle use).
    Eigen::Vector3d rotationVector() const;
    // The relative rotation since the start, in body1's axes at the start.
    Eigen::Quaterniond relativeRotation() const;
    Eigen::Vector3d worldAxis(int axis) const;
    double twistAngle(int axis) const;
    void setAngle(int axis, double angle);
    double angleRate(int axis) const;
    const dJointFeedback &feedback() const { return m_feedback; }

private:
    Eigen::Quaterniond q1() const;
    Eigen::Quaterniond q2() const;
    dJointID m_joint = nullptr;
    Body *m_body1, *m_body2;
    bool m_swapped = false; // ODE's body1 is our body2 (our body1 is World)
    Eigen::Vector3d m_localAxes[3];   // in our body1's frame (world when body1 is World)
    Eigen::Quaterniond m_start1, m_start2;
    dJointFeedback m_feedback{};
};

} // namespace gaitsym
