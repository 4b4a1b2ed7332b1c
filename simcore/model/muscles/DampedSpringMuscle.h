// SPDX-License-Identifier: GPL-3.0-or-later
// DampedSpringMuscle: a spring-damper that can only pull (a ligament or a passive muscle),
// scaled by its activation.
#pragma once

#include "Muscle.h"

namespace gaitsym {

class DampedSpringMuscle : public Muscle {
public:
    DampedSpringMuscle(const MuscleDescription &description, std::unique_ptr<Strap> strap);
    void setActivation(double activation, double dt) override;
    double activation() const override { return m_activation; }
    double metabolicPower() const override { return 0; }
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;

    // Elastic energy of the spring at its current length: ½·E·A·x²/L0 (0 when slack).
    double elasticEnergy() const;

private:
    double m_activation = 0;
};

} // namespace gaitsym
