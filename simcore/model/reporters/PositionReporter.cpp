// SPDX-License-Identifier: GPL-3.0-or-later
// PositionReporter: world pose of a body-fixed point and frame.
#include "PositionReporter.h"

#include "io/Columns.h"
#include "model/OdeConvert.h"

namespace gaitsym {

Eigen::Vector3d PositionReporter::position() const
{
    return m_body->pointToWorld(m_description.offset);
}

Eigen::Quaterniond PositionReporter::orientation() const
{
    return (m_body->orientation() * m_description.offsetOrientation).normalized();
}

Eigen::Vector3d PositionReporter::velocity() const
{
    dVector3 v;
    const Eigen::Vector3d &p = m_description.offset;
    dBodyGetRelPointVel(m_body->odeBody(), p.x(), p.y(), p.z(), v);
    return toEigen(v);
}

std::string PositionReporter::dumpHeader() const { return "Time\tXP\tYP\tZP\tQW\tQX\tQY\tQZ"; }

void PositionReporter::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendVector(row, position());
    appendQuaternion(row, orientation());
}

} // namespace gaitsym
