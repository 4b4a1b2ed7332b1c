// SPDX-License-Identifier: GPL-3.0-or-later
// UniversalJoint: ODE's universal joint with both axes as given (GaitSym 2014 used a Hinge2
// joint and lost the second axis).
#include "UniversalJoint.h"

#include "io/Columns.h"
#include "model/OdeConvert.h"

namespace gaitsym {

UniversalJoint::UniversalJoint(const JointDescription &d, Body *body1, Body *body2,
                               dWorldID world)
    : Joint(d, body1, body2)
{
    attach(dJointCreateUniversal(world, nullptr));
    dJointSetUniversalAnchor(m_joint, d.anchor.x(), d.anchor.y(), d.anchor.z());
    dJointSetUniversalAxis1(m_joint, d.axis.x(), d.axis.y(), d.axis.z());
    dJointSetUniversalAxis2(m_joint, d.axis2.x(), d.axis2.y(), d.axis2.z());
}

Eigen::Vector3d UniversalJoint::anchor() const
{
    dVector3 v;
    dJointGetUniversalAnchor(m_joint, v);
    return toEigen(v);
}

Eigen::Vector3d UniversalJoint::anchor2() const
{
    dVector3 v;
    dJointGetUniversalAnchor2(m_joint, v);
    return toEigen(v);
}

Eigen::Vector3d UniversalJoint::axis1() const
{
    dVector3 v;
    dJointGetUniversalAxis1(m_joint, v);
    return toEigen(v);
}

Eigen::Vector3d UniversalJoint::axis2() const
{
    dVector3 v;
    dJointGetUniversalAxis2(m_joint, v);
    return toEigen(v);
}

std::string UniversalJoint::dumpHeader() const
{
    return std::string("Time\tXP\tYP\tZP\tXA1\tYA1\tZA1\tAngle1\tAngleRate1\tXA2\tYA2\tZA2\t"
                       "Angle2\tAngleRate2\t") +
           feedbackHeader();
}

void UniversalJoint::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendVector(row, anchor());
    appendVector(row, axis1());
    appendNumber(row, dJointGetUniversalAngle1(m_joint));
    appendNumber(row, dJointGetUniversalAngle1Rate(m_joint));
    appendVector(row, axis2());
    appendNumber(row, dJointGetUniversalAngle2(m_joint));
    appendNumber(row, dJointGetUniversalAngle2Rate(m_joint));
    appendFeedback(row);
}

} // namespace gaitsym
