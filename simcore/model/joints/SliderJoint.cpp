// SPDX-License-Identifier: GPL-3.0-or-later
// SliderJoint: ODE slider; stops are given relative to the reference distance.
#include "SliderJoint.h"

#include "io/Columns.h"
#include "model/OdeConvert.h"

namespace gaitsym {

SliderJoint::SliderJoint(const JointDescription &d, Body *body1, Body *body2, dWorldID world)
    : Joint(d, body1, body2)
{
    attach(dJointCreateSlider(world, nullptr));
    dJointSetSliderAxis(m_joint, d.axis.x(), d.axis.y(), d.axis.z());
    if (d.hasStops) {
        const double lo = d.loStop - d.startReference, hi = d.hiStop - d.startReference;
        dJointSetSliderParam(m_joint, dParamHiStop, hi);
        dJointSetSliderParam(m_joint, dParamLoStop, lo);
        dJointSetSliderParam(m_joint, dParamHiStop, hi);
    }
    if (d.stop.cfm)
        dJointSetSliderParam(m_joint, dParamStopCFM, *d.stop.cfm);
    if (d.stop.erp)
        dJointSetSliderParam(m_joint, dParamStopERP, *d.stop.erp);
    dJointSetSliderParam(m_joint, dParamBounce, d.stop.bounce);
}

Eigen::Vector3d SliderJoint::axis() const
{
    dVector3 v;
    dJointGetSliderAxis(m_joint, v);
    return toEigen(v);
}

double SliderJoint::distance() const
{
    return dJointGetSliderPosition(m_joint) + m_description.startReference;
}

std::string SliderJoint::dumpHeader() const
{
    return std::string("Time\tXA\tYA\tZA\tDistance\tDistanceRate\t") + feedbackHeader();
}

void SliderJoint::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendVector(row, axis());
    appendNumber(row, distance());
    appendNumber(row, distanceRate());
    appendFeedback(row);
}

} // namespace gaitsym
