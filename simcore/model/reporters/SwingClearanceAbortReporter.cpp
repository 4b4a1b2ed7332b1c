// SPDX-License-Identifier: GPL-3.0-or-later
// SwingClearanceAbortReporter: aborts when height <= HeightThreshold and forward speed >=
// VelocityThreshold (GaitSym 2014's rule).
#include "SwingClearanceAbortReporter.h"

#include "io/Columns.h"

namespace gaitsym {

double SwingClearanceAbortReporter::speed() const
{
    const Eigen::Vector3d v = velocity();
    if (m_description.directionAxis)
        return v.dot(*m_description.directionAxis);
    Eigen::Vector3d horizontal = v;
    horizontal[m_description.upAxis] = 0;
    return horizontal.norm();
}

std::optional<std::string> SwingClearanceAbortReporter::abortReason() const
{
    if (height() <= m_description.heightThreshold && speed() >= m_description.velocityThreshold)
        return "Reporter Abort in: " + id();
    return std::nullopt;
}

std::string SwingClearanceAbortReporter::dumpHeader() const
{
    return "Time\tXP\tYP\tZP\tXV\tYV\tZV\theight\tvelocity";
}

void SwingClearanceAbortReporter::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendVector(row, position());
    appendVector(row, velocity());
    appendNumber(row, height());
    appendNumber(row, speed());
}

} // namespace gaitsym
