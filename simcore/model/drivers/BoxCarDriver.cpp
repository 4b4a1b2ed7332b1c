// SPDX-License-Identifier: GPL-3.0-or-later
// BoxCarDriver, StackedBoxCarDriver (the sum of several box cars) and FixedDriver.
#include "BoxCarDriver.h"

#include "CyclicDriver.h"
#include "StepDriver.h"

#include <cmath>

namespace gaitsym {

double BoxCarDriver::boxCar(double time, double cycle, double delay, double width, double height)
{
    const double phase = time / cycle - std::floor(time / cycle);
    delay -= std::floor(delay);
    width -= std::floor(width);
    const double end = delay + width;
    const bool high = end < 1 ? (phase > delay && phase < end) : (phase < end - 1 || phase > delay);
    return high ? height : 0;
}

double BoxCarDriver::rawValue(double time) const
{
    const auto &d = m_description;
    return boxCar(time, d.cycleTime, d.delay, d.width, d.height);
}

double StackedBoxCarDriver::rawValue(double time) const
{
    const auto &d = m_description;
    double sum = 0;
    for (size_t i = 0; i < d.cycleTimes.size(); ++i)
        sum += BoxCarDriver::boxCar(time, d.cycleTimes[i], d.delays[i], d.widths[i], d.heights[i]);
    return sum;
}

std::unique_ptr<Driver> createDriver(const DriverDescription &d, Drivable *target)
{
    switch (d.type) {
    case DriverType::Cyclic:
        return std::make_unique<CyclicDriver>(d, target);
    case DriverType::Step:
        return std::make_unique<StepDriver>(d, target);
    case DriverType::BoxCar:
        return std::make_unique<BoxCarDriver>(d, target);
    case DriverType::StackedBoxCar:
        return std::make_unique<StackedBoxCarDriver>(d, target);
    case DriverType::Fixed:
        return std::make_unique<FixedDriver>(d, target);
    }
    return nullptr;
}

} // namespace gaitsym
