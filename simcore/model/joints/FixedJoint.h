// SPDX-License-Identifier: GPL-3.0-or-later
// FixedJoint: welds two bodies in their starting pose.
#pragma once

#include "Joint.h"

namespace gaitsym {

class FixedJoint : public Joint {
public:
    FixedJoint(const JointDescription &description, Body *body1, Body *body2, dWorldID world);
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
};

} // namespace gaitsym
