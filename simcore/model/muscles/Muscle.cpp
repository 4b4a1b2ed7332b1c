// SPDX-License-Identifier: GPL-3.0-or-later
// Muscle: shared muscle behaviour.
#include "Muscle.h"

namespace gaitsym {

Muscle::Muscle(const MuscleDescription &description, std::unique_ptr<Strap> strap)
    : m_description(description), m_strap(std::move(strap))
{
}

void Muscle::lateInitialise()
{
    m_strap->calculate(0);
    if (m_description.savedStrapLength)
        m_strap->restore(*m_description.savedStrapLength, *m_description.savedStrapVelocity);
}

} // namespace gaitsym
