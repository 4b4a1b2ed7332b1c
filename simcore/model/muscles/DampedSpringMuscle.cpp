// SPDX-License-Identifier: GPL-3.0-or-later
// DampedSpringMuscle: tension = a·A·(E·ε + D·dε/dt) with ε = (L − L0)/L0, the strain rate
// positive while lengthening (the manual's "dampingStress = −strainRate × Damping" counts the
// rate positive while shortening). No tension while slack (ε ≤ 0) and none pushing, as in
// GaitSym 2014; the activation is not limited. A spring does no metabolic work.
#include "DampedSpringMuscle.h"

#include "io/Columns.h"

#include <algorithm>

namespace gaitsym {

DampedSpringMuscle::DampedSpringMuscle(const MuscleDescription &d, std::unique_ptr<Strap> strap)
    : Muscle(d, std::move(strap)) {}

void DampedSpringMuscle::setActivation(double activation, double) {
    m_driven = true;
    m_activation = activation;
    const double l0 = m_description.unloadedLength;
    const double strain = (m_strap->length() - l0) / l0;
    const double elasticStress = strain * m_description.springConstant;
    if (elasticStress <= 0) {
        m_tension = 0;
        return;
    }
    const double strainRate = m_strap->velocity() / l0;
    const double dampingStress = strainRate * m_description.damping;
    m_tension = std::max((elasticStress + dampingStress) * m_description.area * m_activation, 0.0);
}

double DampedSpringMuscle::elasticEnergy() const {
    const double l0 = m_description.unloadedLength;
    const double x = m_strap->length() - l0;
    return x > 0 ? 0.5 * m_description.springConstant * m_description.area * x * x / l0 : 0;
}

std::string DampedSpringMuscle::dumpHeader() const {
    return "Time\tact\ttension\tlength\tvelocity\tPMECH";
}

void DampedSpringMuscle::dumpRow(std::string &row, double time) const {
    for (double value : {time, m_activation, m_tension, m_strap->length(), m_strap->velocity(),
                         m_strap->velocity() * m_tension})
        appendNumber(row, value);
}

} // namespace gaitsym
