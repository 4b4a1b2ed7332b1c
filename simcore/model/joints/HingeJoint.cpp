// SPDX-License-Identifier: GPL-3.0-or-later
// HingeJoint: ODE hinge with GaitSym 2014's stop shifting (stops are given relative to the
// reference pose; beyond ±π they mean no stop) and its stop-torque abort.
#include "HingeJoint.h"

#include "io/Columns.h"
#include "model/OdeConvert.h"

#include <algorithm>
#include <cmath>

namespace gaitsym {

HingeJoint::HingeJoint(const JointDescription &d, Body *body1, Body *body2, dWorldID world)
    : Joint(d, body1, body2)
{
    attach(dJointCreateHinge(world, nullptr));
    setAnchor(dJointSetHingeAnchor);
    dJointSetHingeAxis(m_joint, d.axis.x(), d.axis.y(), d.axis.z());
    if (d.hasStops) {
        double lo = d.loStop - d.startReference;
        double hi = d.hiStop - d.startReference;
        if (lo < -M_PI)
            lo = -dInfinity;
        if (hi > M_PI)
            hi = dInfinity;
        dJointSetHingeParam(m_joint, dParamHiStop, hi);
        dJointSetHingeParam(m_joint, dParamLoStop, lo);
        dJointSetHingeParam(m_joint, dParamHiStop, hi);
    }
    if (d.stop.cfm)
        dJointSetHingeParam(m_joint, dParamStopCFM, *d.stop.cfm);
    if (d.stop.erp)
        dJointSetHingeParam(m_joint, dParamStopERP, *d.stop.erp);
    dJointSetHingeParam(m_joint, dParamBounce, d.stop.bounce);
    // The window fills as the run goes, so a window of 2e9 steps costs memory only for the
    // steps run (it used to be allocated whole: 16 GB from a few bytes of model file). Room
    // for the first 65536 steps is taken now, so that short windows never allocate later.
    if (d.stopTorqueWindow > 1) {
        m_windowSize = size_t(d.stopTorqueWindow);
        m_window.reserve(std::min<size_t>(m_windowSize, 65536));
    }
    // The torque is only needed for a limit or the dump.
    m_limited = std::isfinite(d.loStopTorqueLimit) || std::isfinite(d.hiStopTorqueLimit);
}

Eigen::Vector3d HingeJoint::anchor() const
{
    dVector3 v;
    dJointGetHingeAnchor(m_joint, v);
    return toEigen(v);
}

Eigen::Vector3d HingeJoint::anchor2() const
{
    dVector3 v;
    dJointGetHingeAnchor2(m_joint, v);
    return toEigen(v);
}

Eigen::Vector3d HingeJoint::axis() const
{
    dVector3 v;
    dJointGetHingeAxis(m_joint, v);
    return toEigen(v);
}

double HingeJoint::angle() const
{
    return dJointGetHingeAngle(m_joint) + m_description.startReference;
}

double HingeJoint::angleRate() const { return dJointGetHingeAngleRate(m_joint); }

void HingeJoint::update(double time)
{
    // The total constraint torque about the axis at the anchor, from the previous step's
    // feedback on body1, moved from body1's centre of mass to the anchor. Nothing is measured
    // before the first step.
    if (time <= 0 || !(m_dumped || m_limited)) {
        m_axisTorque = 0;
        return;
    }
    const Eigen::Vector3d f1 = toEigen(m_feedback.f1), t1 = toEigen(m_feedback.t1);
    const Eigen::Vector3d a = anchor();
    // f1 and t1 act on ODE's first body, which is Body2 when Body1 is World.
    dBodyID first = dJointGetBody(m_joint, 0);
    const Eigen::Vector3d com = first ? toEigen(dBodyGetPosition(first)) : Eigen::Vector3d::Zero();
    m_axisTorque = (t1 + (com - a).cross(f1)).dot(axis());
    if (m_windowSize == 0) {
        m_meanAxisTorque = m_axisTorque;
        return;
    }
    // Moving mean over the window, divided by the full window from the start (as in 2014: the
    // steps before the start count as 0).
    if (m_window.size() < m_windowSize) {
        m_windowSum += m_axisTorque;
        m_window.push_back(m_axisTorque);
    } else {
        m_windowSum += m_axisTorque - m_window[m_windowNext];
        m_window[m_windowNext] = m_axisTorque;
        m_windowNext = (m_windowNext + 1) % m_windowSize;
    }
    m_meanAxisTorque = m_windowSum / double(m_windowSize);
}

std::optional<std::string> HingeJoint::abortReason() const
{
    if (m_meanAxisTorque < m_description.loStopTorqueLimit)
        return "LoStopTorqueLimit error in: " + id();
    if (m_meanAxisTorque > m_description.hiStopTorqueLimit)
        return "HiStopTorqueLimit error in: " + id();
    return std::nullopt;
}

std::string HingeJoint::dumpHeader() const
{
    return std::string("Time\tXP\tYP\tZP\tXA\tYA\tZA\tAngle\tAngleRate\t") + feedbackHeader() +
           "\tStopTorque";
}

void HingeJoint::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendVector(row, anchor());
    appendVector(row, axis());
    appendNumber(row, angle());
    appendNumber(row, angleRate());
    appendFeedback(row);
    appendNumber(row, m_axisTorque);
}

} // namespace gaitsym
