// SPDX-License-Identifier: GPL-3.0-or-later
// FixedJoint: ODE fixed joint; its dump is the joint feedback (GaitSym 2014 wrote only a name).
#include "FixedJoint.h"

#include "io/Columns.h"

namespace gaitsym {

FixedJoint::FixedJoint(const JointDescription &d, Body *body1, Body *body2, dWorldID world)
    : Joint(d, body1, body2)
{
    attach(dJointCreateFixed(world, nullptr));
    dJointSetFixed(m_joint);
}

std::string FixedJoint::dumpHeader() const { return std::string("Time\t") + feedbackHeader(); }

void FixedJoint::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendFeedback(row);
}

} // namespace gaitsym
