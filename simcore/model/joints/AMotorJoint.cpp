// SPDX-License-Identifier: GPL-3.0-or-later
// AMotorJoint: a one-axis user-mode angular motor fixed to body1; its angle (the twist of the
// relative rotation about the axis since the start) is set every step for the stops.
#include "AMotorJoint.h"

#include "io/Columns.h"
#include "model/OdeConvert.h"

namespace gaitsym {

namespace {
struct OneAxis {
    Eigen::Vector3d axes[3];
    explicit OneAxis(const Eigen::Vector3d &a) : axes{a, a, a} {}
};
} // namespace

AMotorJoint::AMotorJoint(const JointDescription &d, Body *body1, Body *body2, dWorldID world)
    : Joint(d, body1, body2), m_motor(world, body1, body2, 1, OneAxis(d.axis).axes)
{
    dJointSetFeedback(m_motor.odeJoint(), &m_feedback);
    if (d.hasStops)
        m_motor.setStops(0, d.loStop, d.hiStop);
    m_motor.setParameter(0, dParamBounce, 0);
    if (d.maxTorque)
        m_motor.setVelocity(0, d.targetVelocity, *d.maxTorque);
}

void AMotorJoint::update(double) { m_motor.setAngle(0, angle()); }

std::string AMotorJoint::dumpHeader() const
{
    return std::string("Time\t") + feedbackHeader() + "\tARV\tAT\tPower";
}

void AMotorJoint::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendFeedback(row);
    // Relative angular velocity (body2 relative to body1, as GaitSym 2014 reports it), the
    // motor torque about the axis on body1, and their product.
    const double arv = -angleRate();
    const double at = toEigen(m_feedback.t1).dot(axis());
    appendNumber(row, arv);
    appendNumber(row, at);
    appendNumber(row, arv * at);
}

} // namespace gaitsym
