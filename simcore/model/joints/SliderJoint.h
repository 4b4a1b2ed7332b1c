// SPDX-License-Identifier: GPL-3.0-or-later
// SliderJoint: one translational freedom along an axis, with stops.
#pragma once

#include "Joint.h"

namespace gaitsym {

class SliderJoint : public Joint {
public:
    SliderJoint(const JointDescription &description, Body *body1, Body *body2, dWorldID world);
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
    Eigen::Vector3d axis() const;
    double distance() const; // including StartDistanceReference
    double distanceRate() const { return dJointGetSliderPositionRate(m_joint); }
};

} // namespace gaitsym
