// SPDX-License-Identifier: GPL-3.0-or-later
// BallJoint: ODE ball joint; FixedEuler stops use ODE's Euler-mode angular motor (Axis0 on body1,
// Axis2 on body2), UserEuler stops a user-mode motor whose three angles we compute as a
// rotation about Axis0, then Axis1, then Axis2.
#include "BallJoint.h"

#include "io/Columns.h"
#include "model/OdeConvert.h"

namespace gaitsym {

BallJoint::BallJoint(const JointDescription &d, Body *body1, Body *body2, dWorldID world)
    : Joint(d, body1, body2)
{
    attach(dJointCreateBall(world, nullptr));
    setAnchor(dJointSetBallAnchor);
    if (d.axisMode == BallAxisMode::FixedEuler) {
        m_eulerMotor = dJointCreateAMotor(world, nullptr);
        dJointAttach(m_eulerMotor, body1 ? body1->odeBody() : nullptr,
                     body2 ? body2->odeBody() : nullptr);
        dJointSetAMotorMode(m_eulerMotor, dAMotorEuler);
        dJointSetAMotorAxis(m_eulerMotor, 0, 1, d.ballAxes[0].x(), d.ballAxes[0].y(),
                            d.ballAxes[0].z());
        dJointSetAMotorAxis(m_eulerMotor, 2, 2, d.ballAxes[2].x(), d.ballAxes[2].y(),
                            d.ballAxes[2].z());
        for (int i = 0; i < 3; ++i) {
            dJointSetAMotorParam(m_eulerMotor, dParamHiStop + dParamGroup * i, d.ballHi[i]);
            dJointSetAMotorParam(m_eulerMotor, dParamLoStop + dParamGroup * i, d.ballLo[i]);
            dJointSetAMotorParam(m_eulerMotor, dParamHiStop + dParamGroup * i, d.ballHi[i]);
            dJointSetAMotorParam(m_eulerMotor, dParamBounce + dParamGroup * i, 0);
        }
        dJointSetFeedback(m_eulerMotor, &m_motorFeedback);
    } else if (d.axisMode == BallAxisMode::UserEuler) {
        m_userMotor = std::make_unique<AngularMotor>(world, body1, body2, 3, d.ballAxes);
        for (int i = 0; i < 3; ++i)
            m_userMotor->setStops(i, d.ballLo[i], d.ballHi[i]);
        // Angles are extracted in the basis of the three axes (body1's starting frame).
        const Eigen::Quaterniond q1 = body1 ? body1->orientation() : Eigen::Quaterniond::Identity();
        for (int i = 0; i < 3; ++i)
            m_userBasis.col(i) = q1.conjugate() * d.ballAxes[i];
        if (m_userBasis.determinant() < 0) {
            m_userBasis.col(2) *= -1;
            m_userSign = -1;
        }
    }
}

BallJoint::~BallJoint()
{
    if (m_eulerMotor)
        dJointDestroy(m_eulerMotor);
}

Eigen::Vector3d BallJoint::anchor() const
{
    dVector3 v;
    dJointGetBallAnchor(m_joint, v);
    return toEigen(v);
}

Eigen::Vector3d BallJoint::anchor2() const
{
    dVector3 v;
    dJointGetBallAnchor2(m_joint, v);
    return toEigen(v);
}

Eigen::Vector3d BallJoint::angles() const
{
    if (m_eulerMotor)
        return Eigen::Vector3d(dJointGetAMotorAngle(m_eulerMotor, 0),
                               dJointGetAMotorAngle(m_eulerMotor, 1),
                               dJointGetAMotorAngle(m_eulerMotor, 2));
    if (m_userMotor) {
        const Eigen::Matrix3d R = m_userMotor->relativeRotation().toRotationMatrix();
        const Eigen::Matrix3d inBasis = m_userBasis.transpose() * R * m_userBasis;
        // R = Rx(a) Ry(b) Rz(c) in the axes' basis.
        const double b = std::asin(std::clamp(inBasis(0, 2), -1.0, 1.0));
        const double a = std::atan2(-inBasis(1, 2), inBasis(2, 2));
        const double c = std::atan2(-inBasis(0, 1), inBasis(0, 0));
        return Eigen::Vector3d(a, b, m_userSign * c);
    }
    return Eigen::Vector3d::Zero();
}

void BallJoint::update(double)
{
    if (!m_userMotor)
        return;
    const Eigen::Vector3d a = angles();
    for (int i = 0; i < 3; ++i)
        m_userMotor->setAngle(i, a[i]);
}

std::string BallJoint::dumpHeader() const
{
    return std::string("Time\tXP\tYP\tZP\ttheta0\ttheta1\ttheta2\t") + feedbackHeader() +
           "\tMotorFX1\tMotorFY1\tMotorFZ1\tMotorTX1\tMotorTY1\tMotorTZ1\tMotorFX2\tMotorFY2\t"
           "MotorFZ2\tMotorTX2\tMotorTY2\tMotorTZ2";
}

void BallJoint::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendVector(row, anchor());
    appendVector(row, angles());
    appendFeedback(row);
    const dJointFeedback &m = m_userMotor ? m_userMotor->feedback() : m_motorFeedback;
    for (const dReal *v : {m.f1, m.t1, m.f2, m.t2})
        appendVector(row, toEigen(v));
}

} // namespace gaitsym
