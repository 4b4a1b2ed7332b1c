// SPDX-License-Identifier: GPL-3.0-or-later
// VectorDataTarget: a position; the error is the Euclidean distance from the target point.
#pragma once

#include "DataTarget.h"

namespace gaitsym {

class VectorDataTarget : public DataTarget {
public:
    using DataTarget::DataTarget;
    std::string dumpHeader() const override
    {
        return "Time\tTargetX\tTargetY\tTargetZ\tActualX\tActualY\tActualZ\tDistance";
    }

protected:
    double error(const double *target) const override
    {
        return (m_source.position() - Eigen::Vector3d(target[0], target[1], target[2])).norm();
    }
    std::vector<double> actual() const override
    {
        const Eigen::Vector3d p = m_source.position();
        return {p.x(), p.y(), p.z()};
    }
};

} // namespace gaitsym
