// SPDX-License-Identifier: GPL-3.0-or-later
// Driver: range clipping and the dump shared by every driver type.
#include "Driver.h"

#include "io/Columns.h"

#include <algorithm>

namespace gaitsym {

Driver::Driver(const DriverDescription &description, Drivable *target)
    : m_description(description), m_target(target)
{
}

double Driver::value(double time) const
{
    const double v = rawValue(time);
    if (m_description.range)
        return std::clamp(v, m_description.range->first, m_description.range->second);
    return v;
}

void Driver::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendNumber(row, value(time));
}

} // namespace gaitsym
