// SPDX-License-Identifier: GPL-3.0-or-later
// BoxCarDriver and StackedBoxCarDriver: rectangular pulses repeating every cycle.
#pragma once

#include "Driver.h"

namespace gaitsym {

class BoxCarDriver : public Driver {
public:
    using Driver::Driver;
    double cycleTime() const override { return m_description.cycleTime; }
    // Height while the phase (t mod cycle) / cycle lies strictly between delay and
    // delay + width (wrapping past 1), otherwise 0.
    static double boxCar(double time, double cycle, double delay, double width, double height);

protected:
    double rawValue(double time) const override;
};

class StackedBoxCarDriver : public Driver {
public:
    using Driver::Driver;
    double cycleTime() const override { return m_description.cycleTimes.front(); }

protected:
    double rawValue(double time) const override;
};

class FixedDriver : public Driver {
public:
    using Driver::Driver;

protected:
    double rawValue(double) const override { return m_description.value; }
};

} // namespace gaitsym
