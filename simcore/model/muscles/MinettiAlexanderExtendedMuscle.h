// SPDX-License-Identifier: GPL-3.0-or-later
// MinettiAlexanderExtendedMuscle: the Minetti-Alexander contractile element with linear series
// and parallel elasticity and optional first-order activation kinetics (deprecated in GaitSym).
#pragma once

#include "Muscle.h"

namespace gaitsym {

class MinettiAlexanderExtendedMuscle : public Muscle {
public:
    MinettiAlexanderExtendedMuscle(const MuscleDescription &description,
                                   std::unique_ptr<Strap> strap, const CorrectionSet &corrections);
    void lateInitialise() override;
    void setActivation(double activation, double dt) override;
    double activation() const override { return m_activation; }
    double metabolicPower() const override;
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
    // TendonLength (resolved), InitialFibreLength (the last fibre length), StartActivation
    // (with ActivationKinetics) and SerialStiffness (when sized with 1 mm).
    std::vector<std::pair<std::string, std::string>> stateAttributes() const override;

    // Activation kinetics at a fixed 50% fast-twitch fibre fraction (Umberger et al. 2003,
    // eq. 4): τact = 80 − 0.47·0.5 ms, τdeact = 90 − 0.56·0.5 ms, as GaitSym 2014 fixed them.
    static constexpr double activationTimeConstant = 80e-3 - 0.47e-3 * 0.5;
    static constexpr double deactivationTimeConstant = 90e-3 - 0.56e-3 * 0.5;
    static constexpr double minimumActivation = 0.001;

    double serialSlackLength() const { return m_serialSlack; }
    double parallelSlackLength() const { return m_parallelSlack; }
    double serialStiffness() const { return m_serialStiffness; }
    double parallelStiffness() const { return m_parallelStiffness; }
    double fibreLength() const { return m_fibreLength; }   // lpe
    double serialLength() const { return m_serialLength; } // lse
    double contractileForce() const { return m_contractileForce; }
    double parallelForce() const { return m_parallelForce; }
    double serialForce() const { return m_serialForce; }
    double contractileVelocity() const { return m_contractileVelocity; }
    double serialElasticEnergy() const;
    double parallelElasticEnergy() const;

private:
    double m_f0, m_vMax, m_k;
    double m_serialSlack, m_serialStiffness;
    double m_parallelSlack, m_parallelStiffness;
    double m_stimulation = 0, m_activation = 0;
    double m_previousFibreLength = -1;
    double m_fibreLength = 0, m_serialLength = 0;
    double m_contractileForce = 0, m_parallelForce = 0, m_serialForce = 0;
    double m_contractileVelocity = 0;
    // GaitSym 2014 without a parallel spring (no mae-first-step): the first step's fibre
    // velocity is taken against a previous length of −1 m, and lengthening is not capped.
    bool m_firstStepFromMinusOne = false;
    double (*m_forceVelocity)(double, double);
};

} // namespace gaitsym
