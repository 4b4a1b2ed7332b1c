// SPDX-License-Identifier: GPL-3.0-or-later
// FloatingHingeJoint: rotation only about one axis, translation free (built from stock ODE).
#pragma once

#include "Joint.h"

namespace gaitsym {

class FloatingHingeJoint : public Joint {
public:
    FloatingHingeJoint(const JointDescription &description, Body *body1, Body *body2,
                       dWorldID world);
    void update(double time) override;
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
    double angle() const;
    Eigen::Vector3d axis() const { return m_motor.worldAxis(0); }

private:
    AngularMotor m_motor;
    bool m_stops = false;
};

} // namespace gaitsym
