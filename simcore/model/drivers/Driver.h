// SPDX-License-Identifier: GPL-3.0-or-later
// Driver: a time-dependent value applied to a muscle or controller every step.
#pragma once

#include "config/ModelDescription.h"
#include "model/muscles/Muscle.h"

#include <memory>
#include <string>

namespace gaitsym {

class Driver {
public:
    Driver(const DriverDescription &description, Drivable *target);
    virtual ~Driver() = default;
    const std::string &id() const { return m_description.id; }
    const DriverDescription &description() const { return m_description; }
    Drivable *target() const { return m_target; }

    // The value at time t, clipped to DriverRange when one is given.
    double value(double time) const;
    // The cycle time, for -T / OutputModelStateAtCycle (0 for drivers that do not cycle).
    virtual double cycleTime() const { return 0; }

    std::string dumpHeader() const { return "Time\tValue"; }
    void dumpRow(std::string &row, double time) const;

protected:
    virtual double rawValue(double time) const = 0;
    DriverDescription m_description;
    Drivable *m_target;
};

std::unique_ptr<Driver> createDriver(const DriverDescription &description, Drivable *target);

} // namespace gaitsym
