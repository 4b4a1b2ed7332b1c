// SPDX-License-Identifier: GPL-3.0-or-later
// BallJoint: three rotational freedoms about an anchor, with optional Euler-angle stops.
#pragma once

#include "Joint.h"

namespace gaitsym {

class BallJoint : public Joint {
public:
    BallJoint(const JointDescription &description, Body *body1, Body *body2, dWorldID world);
    ~BallJoint() override;
    void update(double time) override;
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
    Eigen::Vector3d anchor() const;
    Eigen::Vector3d anchor2() const;
    Eigen::Vector3d angles() const;

private:
    dJointID m_eulerMotor = nullptr;             // FixedEuler: ODE's Euler-mode motor
    std::unique_ptr<AngularMotor> m_userMotor;   // UserEuler
    dJointFeedback m_motorFeedback{};
    Eigen::Matrix3d m_userBasis = Eigen::Matrix3d::Identity();
    double m_userSign = 1;
};

} // namespace gaitsym
