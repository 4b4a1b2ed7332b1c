// SPDX-License-Identifier: GPL-3.0-or-later
// HingeJoint: one rotational freedom about an axis, with stops and stop-torque limits.
#pragma once

#include "Joint.h"

#include <vector>

namespace gaitsym {

class HingeJoint : public Joint {
public:
    HingeJoint(const JointDescription &description, Body *body1, Body *body2, dWorldID world);

    void update(double time) override;
    std::optional<std::string> abortReason() const override;
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;

    Eigen::Vector3d anchor() const;
    Eigen::Vector3d anchor2() const;
    Eigen::Vector3d axis() const;
    double angle() const; // including StartAngleReference
    double angleRate() const;
    double axisTorque() const { return m_axisTorque; }
    // The moving mean of axisTorque() over StopTorqueWindow steps, which the torque limits test.
    double meanAxisTorque() const { return m_meanAxisTorque; }

private:
    double m_axisTorque = 0;     // constraint torque about the axis at the last update
    double m_meanAxisTorque = 0; // its moving mean over StopTorqueWindow steps
    size_t m_windowSize = 0;     // StopTorqueWindow when over 1, else 0
    std::vector<double> m_window; // the last torques, up to m_windowSize of them
    size_t m_windowNext = 0;
    double m_windowSum = 0;
    bool m_limited = false;
};

} // namespace gaitsym
