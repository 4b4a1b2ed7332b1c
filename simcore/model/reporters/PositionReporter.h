// SPDX-License-Identifier: GPL-3.0-or-later
// PositionReporter: a point and orientation fixed to a body, reported in world coordinates.
#pragma once

#include "Reporter.h"

namespace gaitsym {

class PositionReporter : public Reporter {
public:
    using Reporter::Reporter;

    Eigen::Vector3d position() const;
    Eigen::Quaterniond orientation() const;
    Eigen::Vector3d velocity() const;

    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
};

} // namespace gaitsym
