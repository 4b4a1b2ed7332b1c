// SPDX-License-Identifier: GPL-3.0-or-later
// TorqueReporter: the moment arm is Σ (p − pivot) × u over the strap's force points on the
// body (u the direction the tension pulls the body at p); the torque is the tension times it.
// Both are given in world axes, in the body's axes and in the axis triad (the Axis, then two
// perpendiculars), so the first axis component is the effective moment arm about a hinge.
#include "TorqueReporter.h"

#include "io/Columns.h"

#include <cmath>

namespace gaitsym {

TorqueReporter::TorqueReporter(const ReporterDescription &d, Body *body, const Muscle *muscle)
    : Reporter(d, body), m_muscle(muscle)
{
}

Eigen::Vector3d TorqueReporter::worldMomentArm() const
{
    const Eigen::Vector3d p0 = pivot();
    Eigen::Vector3d arm = Eigen::Vector3d::Zero();
    for (const auto &fp : m_muscle->strap().forcePoints())
        if (fp.body == m_body)
            arm += (fp.point - p0).cross(fp.direction);
    return arm;
}

Eigen::Matrix3d TorqueReporter::axisFrame() const
{
    const Eigen::Quaterniond q = m_body->orientation().normalized();
    const Eigen::Vector3d a = (q * m_description.axis).normalized();
    const Eigen::Vector3d any =
        std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d b = a.cross(any).normalized();
    Eigen::Matrix3d frame;
    frame.col(0) = a;
    frame.col(1) = b;
    frame.col(2) = a.cross(b);
    return frame;
}

std::string TorqueReporter::dumpHeader() const
{
    return "Time\tTension\tWorldTorqueX\tWorldTorqueY\tWorldTorqueZ\tBodyTorqueX\tBodyTorqueY\t"
           "BodyTorqueZ\tAxisTorqueX\tAxisTorqueY\tAxisTorqueZ\tWorldMAX\tWorldMAY\tWorldMAZ\t"
           "BodyMAX\tBodyMAY\tBodyMAZ\tAxisMAX\tAxisMAY\tAxisMAZ";
}

void TorqueReporter::dumpRow(std::string &row, double time) const
{
    const double tension = m_muscle->tension();
    const Eigen::Vector3d arm = worldMomentArm();
    const Eigen::Quaterniond q = m_body->orientation().normalized();
    const Eigen::Vector3d bodyArm = q.conjugate() * arm;
    const Eigen::Vector3d axisArm = axisFrame().transpose() * arm;
    appendNumber(row, time);
    appendNumber(row, tension);
    appendVector(row, tension * arm);
    appendVector(row, tension * bodyArm);
    appendVector(row, tension * axisArm);
    appendVector(row, arm);
    appendVector(row, bodyArm);
    appendVector(row, axisArm);
}

} // namespace gaitsym
