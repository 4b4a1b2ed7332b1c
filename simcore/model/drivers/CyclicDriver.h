// SPDX-License-Identifier: GPL-3.0-or-later
// CyclicDriver: values held (or interpolated) over successive durations, repeating.
#pragma once

#include "Driver.h"

namespace gaitsym {

class CyclicDriver : public Driver {
public:
    CyclicDriver(const DriverDescription &description, Drivable *target);
    double cycleTime() const override { return m_cycle; }

protected:
    double rawValue(double time) const override;

private:
    double m_cycle = 0;
    std::vector<double> m_starts; // start of each interval within the cycle
};

} // namespace gaitsym
