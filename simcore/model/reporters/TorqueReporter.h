// SPDX-License-Identifier: GPL-3.0-or-later
// TorqueReporter: the torque and moment arm of one muscle about a pivot on a body it pulls.
#pragma once

#include "Reporter.h"
#include "model/muscles/Muscle.h"

namespace gaitsym {

class TorqueReporter : public Reporter {
public:
    TorqueReporter(const ReporterDescription &description, Body *body, const Muscle *muscle);
    const Muscle *muscle() const { return m_muscle; }

    Eigen::Vector3d pivot() const { return m_body->pointToWorld(m_description.offset); }
    // The moment arm vector: the torque about the pivot per unit tension (world axes), from
    // the strap's geometry alone.
    Eigen::Vector3d worldMomentArm() const;
    // The axis triad in the world: the primary axis and two perpendicular to it.
    Eigen::Matrix3d axisFrame() const;

    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;

private:
    const Muscle *m_muscle;
};

} // namespace gaitsym
