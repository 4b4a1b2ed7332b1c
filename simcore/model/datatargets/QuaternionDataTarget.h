// SPDX-License-Identifier: GPL-3.0-or-later
// QuaternionDataTarget: an orientation; the error is the angle (radians) between the target
// and the actual orientation.
#pragma once

#include "DataTarget.h"

#include <algorithm>
#include <cmath>

namespace gaitsym {

class QuaternionDataTarget : public DataTarget {
public:
    using DataTarget::DataTarget;
    std::string dumpHeader() const override
    {
        return "Time\tTargetQW\tTargetQX\tTargetQY\tTargetQZ\tActualQW\tActualQX\tActualQY\t"
               "ActualQZ\tAngle";
    }

protected:
    double error(const double *target) const override
    {
        const Eigen::Quaterniond t(target[0], target[1], target[2], target[3]);
        const double d = std::abs(t.normalized().dot(m_source.orientation()));
        return 2 * std::acos(std::min(1.0, d));
    }
    std::vector<double> actual() const override
    {
        const Eigen::Quaterniond q = m_source.orientation();
        return {q.w(), q.x(), q.y(), q.z()};
    }
};

} // namespace gaitsym
