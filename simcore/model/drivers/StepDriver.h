// SPDX-License-Identifier: GPL-3.0-or-later
// StepDriver: values that start at absolute times; the last is held for ever.
#pragma once

#include "Driver.h"

namespace gaitsym {

class StepDriver : public Driver {
public:
    using Driver::Driver;

protected:
    double rawValue(double time) const override;
};

} // namespace gaitsym
