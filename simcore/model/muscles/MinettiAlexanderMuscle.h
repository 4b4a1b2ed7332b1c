// SPDX-License-Identifier: GPL-3.0-or-later
// MinettiAlexanderMuscle: a contractile element with no elasticity.
#pragma once

#include "Muscle.h"

namespace gaitsym {

class MinettiAlexanderMuscle : public Muscle {
public:
    MinettiAlexanderMuscle(const MuscleDescription &description, std::unique_ptr<Strap> strap);
    void setActivation(double activation, double dt) override;
    double activation() const override { return m_activation; }
    double metabolicPower() const override;
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;

    double f0() const { return m_f0; }
    double vMax() const { return m_vMax; }

    // Minetti & Alexander (1997), eq. 1 and 2: tension per unit isometric force at a shortening
    // speed v (positive when shortening), for v in units of VMax and the shape constant k.
    static double forceVelocity(double relativeShortening, double k);
    // As forceVelocity, with lengthening beyond VMax not capped (eq. 2 for any v < 0), as
    // GaitSym 2014's MinettiAlexanderExtended without a parallel spring computes it.
    static double forceVelocityUncappedLengthening(double relativeShortening, double k);
    // Minetti & Alexander (1997), eq. 3: metabolic power per unit (F0 VMax) at full activation.
    static double sigma(double relativeShortening);

private:
    double m_f0, m_vMax;
    double m_activation = 0;
};

} // namespace gaitsym
