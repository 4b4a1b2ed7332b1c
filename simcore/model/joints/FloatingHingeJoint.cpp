// SPDX-License-Identifier: GPL-3.0-or-later
// FloatingHingeJoint: a user-mode angular motor whose two off-axis rotations are locked (a stop
// range of zero width), leaving rotation about the axis and all three translations free. Stops on
// the axis, when given, go on a third motor axis.
#include "FloatingHingeJoint.h"

#include "io/Columns.h"

#include <cmath>

namespace gaitsym {

namespace {
struct AxisSet {
    Eigen::Vector3d axes[3];
    explicit AxisSet(const Eigen::Vector3d &hinge)
    {
        const Eigen::Vector3d any =
            std::abs(hinge.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        axes[0] = hinge.cross(any).normalized();
        axes[1] = hinge.cross(axes[0]).normalized();
        axes[2] = hinge;
    }
};
} // namespace

FloatingHingeJoint::FloatingHingeJoint(const JointDescription &d, Body *body1, Body *body2,
                                       dWorldID world)
    : Joint(d, body1, body2),
      m_motor(world, body1, body2, d.hasStops ? 3 : 2, AxisSet(d.axis).axes)
{
    m_joint = nullptr; // the motor owns the ODE joint
    dJointSetFeedback(m_motor.odeJoint(), &m_feedback);
    for (int i = 0; i < 2; ++i)
        m_motor.setStops(i, 0.0, 0.0);
    if (d.hasStops) {
        m_stops = true;
        double lo = d.loStop - d.startReference, hi = d.hiStop - d.startReference;
        if (lo < -M_PI)
            lo = -dInfinity;
        if (hi > M_PI)
            hi = dInfinity;
        m_motor.setStops(2, lo, hi);
    }
}

void FloatingHingeJoint::update(double)
{
    // Off-axis angles are the small swing components; the axis angle is the twist.
    const Eigen::Vector3d r = m_motor.rotationVector();
    m_motor.setAngle(0, r.dot(m_motor.worldAxis(0)));
    m_motor.setAngle(1, r.dot(m_motor.worldAxis(1)));
    if (m_stops)
        m_motor.setAngle(2, m_motor.twistAngle(2));
}

double FloatingHingeJoint::angle() const
{
    return m_motor.twistAngle(2) + m_description.startReference;
}

std::string FloatingHingeJoint::dumpHeader() const
{
    return std::string("Time\tXA\tYA\tZA\tAngle\tAngleRate\t") + feedbackHeader();
}

void FloatingHingeJoint::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendVector(row, m_motor.worldAxis(2));
    appendNumber(row, angle());
    appendNumber(row, m_motor.angleRate(2));
    appendFeedback(row);
}

} // namespace gaitsym
