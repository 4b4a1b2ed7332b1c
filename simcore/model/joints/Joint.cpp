// SPDX-License-Identifier: GPL-3.0-or-later
// Joint: shared joint machinery: attachment, feedback columns, and the user-mode angular motor.
#include "Joint.h"

#include "io/Columns.h"
#include "model/OdeConvert.h"

#include <cmath>

namespace gaitsym {

Joint::Joint(const JointDescription &description, Body *body1, Body *body2)
    : m_description(description), m_body1(body1), m_body2(body2)
{
}

Joint::~Joint()
{
    if (m_joint)
        dJointDestroy(m_joint);
}

void Joint::attach(dJointID joint)
{
    m_joint = joint;
    dJointAttach(joint, m_body1 ? m_body1->odeBody() : nullptr,
                 m_body2 ? m_body2->odeBody() : nullptr);
    dJointSetFeedback(joint, &m_feedback);
}

const char *Joint::feedbackHeader()
{
    return "FX1\tFY1\tFZ1\tTX1\tTY1\tTZ1\tFX2\tFY2\tFZ2\tTX2\tTY2\tTZ2";
}

void Joint::appendFeedback(std::string &row) const
{
    for (const dReal *v : {m_feedback.f1, m_feedback.t1, m_feedback.f2, m_feedback.t2})
        appendVector(row, toEigen(v));
}

AngularMotor::AngularMotor(dWorldID world, Body *body1, Body *body2, int axisCount,
                           const Eigen::Vector3d *worldAxes)
    : m_body1(body1), m_body2(body2)
{
    m_joint = dJointCreateAMotor(world, nullptr);
    m_swapped = body1 == nullptr;
    dBodyID first = m_swapped ? body2->odeBody() : body1->odeBody();
    dBodyID second = m_swapped ? nullptr : (body2 ? body2->odeBody() : nullptr);
    dJointAttach(m_joint, first, second);
    dJointSetAMotorMode(m_joint, dAMotorUser);
    dJointSetAMotorNumAxes(m_joint, axisCount);
    m_start1 = q1();
    m_start2 = q2();
    for (int i = 0; i < 3; ++i) {
        m_localAxes[i] = m_start1.conjugate() * worldAxes[i];
        // Axes are fixed to our body1 (or to the world when body1 is World).
        if (i < axisCount)
            dJointSetAMotorAxis(m_joint, i, m_swapped ? 0 : 1, worldAxes[i].x(),
                                worldAxes[i].y(), worldAxes[i].z());
    }
    dJointSetFeedback(m_joint, &m_feedback);
}

AngularMotor::~AngularMotor() { dJointDestroy(m_joint); }

Eigen::Quaterniond AngularMotor::q1() const
{
    return m_body1 ? m_body1->orientation().normalized() : Eigen::Quaterniond::Identity();
}

Eigen::Quaterniond AngularMotor::q2() const
{
    return m_body2 ? m_body2->orientation().normalized() : Eigen::Quaterniond::Identity();
}

void AngularMotor::setParameter(int axis, int parameter, double value)
{
    dJointSetAMotorParam(m_joint, parameter + dParamGroup * axis, value);
}

void AngularMotor::setStops(int axis, double lo, double hi)
{
    // With the bodies swapped ODE's angle is minus ours.
    const double odeLo = m_swapped ? -hi : lo;
    const double odeHi = m_swapped ? -lo : hi;
    setParameter(axis, dParamHiStop, odeHi);
    setParameter(axis, dParamLoStop, odeLo);
    setParameter(axis, dParamHiStop, odeHi);
}

void AngularMotor::setVelocity(int axis, double velocity, double maxTorque)
{
    setParameter(axis, dParamVel, m_swapped ? -velocity : velocity);
    setParameter(axis, dParamFMax, maxTorque);
}

Eigen::Quaterniond AngularMotor::relativeRotation() const
{
    // D = R1 R2^T R2_0 R1_0^T in world axes; expressed in body1's starting axes.
    const Eigen::Quaterniond d = q1() * q2().conjugate() * m_start2 * m_start1.conjugate();
    return (m_start1.conjugate() * d * m_start1).normalized();
}

Eigen::Vector3d AngularMotor::rotationVector() const
{
    Eigen::Quaterniond d = (q1() * q2().conjugate() * m_start2 * m_start1.conjugate());
    if (d.w() < 0)
        d.coeffs() *= -1;
    Eigen::AngleAxisd aa(d);
    return aa.axis() * aa.angle();
}

Eigen::Vector3d AngularMotor::worldAxis(int axis) const
{
    return q1() * m_localAxes[axis];
}

double AngularMotor::twistAngle(int axis) const
{
    Eigen::Quaterniond d = (q1() * q2().conjugate() * m_start2 * m_start1.conjugate());
    const Eigen::Vector3d a = worldAxis(axis);
    return 2.0 * std::atan2(d.vec().dot(a), d.w());
}

void AngularMotor::setAngle(int axis, double angle)
{
    double wrapped = std::remainder(angle, 2 * M_PI);
    dJointSetAMotorAngle(m_joint, axis, m_swapped ? -wrapped : wrapped);
}

double AngularMotor::angleRate(int axis) const
{
    const Eigen::Vector3d w1 = m_body1 ? m_body1->angularVelocity() : Eigen::Vector3d::Zero();
    const Eigen::Vector3d w2 = m_body2 ? m_body2->angularVelocity() : Eigen::Vector3d::Zero();
    return (w1 - w2).dot(worldAxis(axis));
}

} // namespace gaitsym
