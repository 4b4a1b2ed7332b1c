// SPDX-License-Identifier: GPL-3.0-or-later
// CyclicDriver: the cycle is the sum of the durations; PhaseDelay (a fraction of the cycle)
// shifts it so that the last values are used for the delay before the first ones:
// t' = (t + cycle (1 − PhaseDelay)) mod cycle. With LinearInterpolation the value ramps from
// each value to the next over its duration, and from the last back to the first.
#include "CyclicDriver.h"

#include <algorithm>
#include <cmath>

namespace gaitsym {

CyclicDriver::CyclicDriver(const DriverDescription &d, Drivable *target) : Driver(d, target)
{
    for (double duration : d.durations) {
        m_starts.push_back(m_cycle);
        m_cycle += duration;
    }
}

double CyclicDriver::rawValue(double time) const
{
    const auto &d = m_description;
    double t = std::fmod(time + (m_cycle - m_cycle * d.phaseDelay), m_cycle);
    if (t < 0)
        t += m_cycle;
    // The interval holding t (the last interval whose start is at or before it).
    size_t i = size_t(std::upper_bound(m_starts.begin(), m_starts.end(), t) - m_starts.begin());
    i = i == 0 ? 0 : i - 1;
    if (!d.linearInterpolation)
        return d.values[i];
    const double next = d.values[(i + 1) % d.values.size()];
    const double fraction = (t - m_starts[i]) / d.durations[i];
    return d.values[i] + (next - d.values[i]) * fraction;
}

} // namespace gaitsym
