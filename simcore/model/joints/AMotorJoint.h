// SPDX-License-Identifier: GPL-3.0-or-later
// AMotorJoint: an angular motor about one axis (stops, a velocity target with a torque limit).
#pragma once

#include "Joint.h"

namespace gaitsym {

class AMotorJoint : public Joint {
public:
    AMotorJoint(const JointDescription &description, Body *body1, Body *body2, dWorldID world);
    void update(double time) override;
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
    double angle() const { return m_motor.twistAngle(0); }
    double angleRate() const { return m_motor.angleRate(0); }
    Eigen::Vector3d axis() const { return m_motor.worldAxis(0); }

private:
    AngularMotor m_motor;
};

} // namespace gaitsym
