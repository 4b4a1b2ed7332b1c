// SPDX-License-Identifier: GPL-3.0-or-later
// ScalarDataTarget: one quantity (a coordinate, a velocity, a hinge angle, an energy).
#pragma once

#include "DataTarget.h"

namespace gaitsym {

class ScalarDataTarget : public DataTarget {
public:
    using DataTarget::DataTarget;
    std::string dumpHeader() const override { return "Time\tTargetV\tActualV\tError"; }
    double value() const;

protected:
    double error(const double *target) const override { return value() - target[0]; }
    std::vector<double> actual() const override { return {value()}; }
};

} // namespace gaitsym
