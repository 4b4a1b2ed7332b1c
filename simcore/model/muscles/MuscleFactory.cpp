// SPDX-License-Identifier: GPL-3.0-or-later
// MuscleFactory: the one place that maps a MUSCLE Type to its class.
#include "DampedSpringMuscle.h"
#include "MinettiAlexanderCompleteMuscle.h"
#include "MinettiAlexanderExtendedMuscle.h"
#include "MinettiAlexanderMuscle.h"
#include "UmbergerGerritsenMartinMuscle.h"

#include <stdexcept>

namespace gaitsym {

std::unique_ptr<Muscle> createMuscle(const MuscleDescription &d, std::unique_ptr<Strap> strap,
                                     const CorrectionSet &corrections)
{
    switch (d.type) {
    case MuscleType::MinettiAlexander:
        return std::make_unique<MinettiAlexanderMuscle>(d, std::move(strap));
    case MuscleType::MinettiAlexanderExtended:
        return std::make_unique<MinettiAlexanderExtendedMuscle>(d, std::move(strap),
                                                                corrections);
    case MuscleType::MinettiAlexanderComplete:
        return std::make_unique<MinettiAlexanderCompleteMuscle>(d, std::move(strap),
                                                                corrections);
    case MuscleType::UmbergerGerritsenMartin:
        return std::make_unique<UmbergerGerritsenMartinMuscle>(d, std::move(strap),
                                                               corrections);
    case MuscleType::DampedSpring:
        return std::make_unique<DampedSpringMuscle>(d, std::move(strap));
    }
    throw std::runtime_error("unknown muscle type " + d.typeName);
}

} // namespace gaitsym
