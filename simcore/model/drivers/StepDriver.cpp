// SPDX-License-Identifier: GPL-3.0-or-later
// StepDriver: value i holds from time i to time i+1 (before the first time, the first value);
// with LinearInterpolation it ramps from value i to value i+1 between those times.
#include "StepDriver.h"

#include <algorithm>

namespace gaitsym {

double StepDriver::rawValue(double time) const
{
    const auto &times = m_description.durations;
    const auto &values = m_description.values;
    size_t i = size_t(std::upper_bound(times.begin(), times.end(), time) - times.begin());
    if (i == 0)
        return values.front();
    --i;
    if (!m_description.linearInterpolation || i + 1 >= values.size())
        return values[i];
    const double fraction = (time - times[i]) / (times[i + 1] - times[i]);
    return values[i] + (values[i + 1] - values[i]) * fraction;
}

} // namespace gaitsym
