// SPDX-License-Identifier: GPL-3.0-or-later
// UniversalJoint: two rotational freedoms about two perpendicular axes through an anchor.
#pragma once

#include "Joint.h"

namespace gaitsym {

class UniversalJoint : public Joint {
public:
    UniversalJoint(const JointDescription &description, Body *body1, Body *body2, dWorldID world);
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
    Eigen::Vector3d anchor() const;
    Eigen::Vector3d anchor2() const;
    Eigen::Vector3d axis1() const;
    Eigen::Vector3d axis2() const;
};

} // namespace gaitsym
