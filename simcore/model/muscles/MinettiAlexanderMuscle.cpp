// SPDX-License-Identifier: GPL-3.0-or-later
// MinettiAlexanderMuscle: the contractile element of Minetti, A. E. & Alexander, R. M. (1997)
// A theory of metabolic costs for bipedal gaits. J. Theor. Biol. 186, 467-476, with the
// muscle-tendon unit's length rate as the fibre velocity (no tendon).
//   F0 = PCA × ForcePerUnitArea, VMax = FibreLength × VMaxFactor, v = −(dL/dt) / VMax,
//   limited to [−1, 1] (so the force is 0 beyond VMax shortening and 1.8 a F0 beyond VMax
//   lengthening, as in GaitSym 2014).
//   Shortening (v ≥ 0):  F = a F0 (1 − v) / (1 + v / k)                         (eq. 1)
//   Lengthening (v < 0): F = a F0 (1.8 − 0.8 (1 + v) / (1 − 7.56 v / k))        (eq. 2)
//   Metabolic power: P = a F0 VMax σ(v),
//   σ(v) = (0.054 + 0.506 v + 2.46 v²) / (1 − 1.13 v + 12.8 v² − 1.64 v³)        (eq. 3)
#include "MinettiAlexanderMuscle.h"

#include "io/Columns.h"

#include <algorithm>

namespace gaitsym {

MinettiAlexanderMuscle::MinettiAlexanderMuscle(const MuscleDescription &d,
                                               std::unique_ptr<Strap> strap)
    : Muscle(d, std::move(strap)), m_f0(d.pca * d.forcePerUnitArea),
      m_vMax(d.fibreLength * d.vMaxFactor)
{
}

double MinettiAlexanderMuscle::forceVelocity(double v, double k)
{
    v = std::clamp(v, -1.0, 1.0);
    if (v >= 0)
        return (1 - v) / (1 + v / k);
    return 1.8 - 0.8 * (1 + v) / (1 - 7.56 * v / k);
}

double MinettiAlexanderMuscle::forceVelocityUncappedLengthening(double v, double k)
{
    if (v >= 0)
        return forceVelocity(v, k);
    return 1.8 - 0.8 * (1 + v) / (1 - 7.56 * v / k);
}

double MinettiAlexanderMuscle::sigma(double v)
{
    v = std::clamp(v, -1.0, 1.0);
    return (0.054 + v * (0.506 + v * 2.46)) / (1 + v * (-1.13 + v * (12.8 - v * 1.64)));
}

void MinettiAlexanderMuscle::setActivation(double activation, double)
{
    m_driven = true;
    m_activation = std::clamp(activation, 0.0, 1.0);
    const double v = -m_strap->velocity() / m_vMax;
    m_tension = m_activation * m_f0 * forceVelocity(v, m_description.activationK);
}

double MinettiAlexanderMuscle::metabolicPower() const
{
    return m_activation * m_f0 * m_vMax * sigma(-m_strap->velocity() / m_vMax);
}

std::string MinettiAlexanderMuscle::dumpHeader() const
{
    return "Time\tVMax\tF0\tK\tAlpha\tFCE\tLCE\tVCE\tPMECH\tPMET";
}

void MinettiAlexanderMuscle::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendNumber(row, m_vMax);
    appendNumber(row, m_f0);
    appendNumber(row, m_description.activationK);
    appendNumber(row, m_activation);
    appendNumber(row, m_tension);
    appendNumber(row, m_strap->length());
    appendNumber(row, m_strap->velocity());
    appendNumber(row, m_strap->velocity() * m_tension);
    appendNumber(row, metabolicPower());
}

} // namespace gaitsym
