// SPDX-License-Identifier: GPL-3.0-or-later
// MinettiAlexanderCompleteMuscle: the Minetti-Alexander contractile element with a force-length
// curve, damped series and parallel elasticity, activation dynamics, balanced by a root finder.
#pragma once

#include "ElasticElement.h"
#include "Muscle.h"

namespace gaitsym {

class MinettiAlexanderCompleteMuscle : public Muscle {
public:
    MinettiAlexanderCompleteMuscle(const MuscleDescription &description,
                                   std::unique_ptr<Strap> strap, const CorrectionSet &corrections);
    void lateInitialise() override;
    void setActivation(double activation, double dt) override;
    double activation() const override { return m_alpha; }
    double metabolicPower() const override;
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
    // TendonLength (resolved), InitialFibreLength (the last fibre length) and StartActivation
    // (the current activation), as GaitSym 2014 wrote them.
    std::vector<std::pair<std::string, std::string>> stateAttributes() const override;

    static constexpr double minimumStimulation = 0.001;
    // Tolerance of the balance (m for the fibre length, N for the accepted force error).
    static constexpr double tolerance = 1e-8;

    // The state of the elements for one fibre length (lpe) of the balance.
    struct Balance {
        double lpe = 0, lse = 0, vce = 0, vse = 0;
        double fpe = 0, fse = 0, targetFce = 0, f0 = 0, fce = 0;
        double error() const { return fce - targetFce; }
    };

    const ElasticElement &serialElement() const { return m_serial; }
    const ElasticElement &parallelElement() const { return m_parallel; }
    double serialDamping() const { return m_serialDamping; }
    double parallelDamping() const { return m_parallelDamping; }
    double activationTimeConstant() const { return m_tActivation; }
    double deactivationTimeConstant() const { return m_tDeactivation; }
    double stimulation() const { return m_stimulation; }
    const Balance &state() const { return m_state; }
    double residual() const { return m_error; }
    // Length-corrected isometric force: Fmax·(1 − 4(lpe/FibreLength − 1)²/Width), at least 0.
    double isometricForce(double lpe) const;
    double serialElasticEnergy() const { return m_serial.energy(m_state.lse); }
    double parallelElasticEnergy() const { return m_parallel.energy(m_state.lpe); }

private:
    Balance evaluate(double lpe) const;
    double restingFibreLength(double length) const;
    // GaitSym 2014's start (no mac-start-fibre): halfway between the shortest fibre,
    // FibreLength·(1 − Width/2), and the longest, the strap length less the tendon's slack.
    double midpointFibreLength(double length) const;

    double m_fmax, m_vMax, m_k, m_width;
    ElasticElement m_serial, m_parallel;
    double m_serialDamping = 0, m_parallelDamping = 0;
    double m_tActivation = 0, m_tDeactivation = 0;
    double m_stimulation = 0, m_alpha = 0;
    bool m_alphaFromFirstStimulation = false;
    bool m_startAtRest = false; // mac-start-fibre
    double m_pmechSign = -1;    // mac-pmech-sign: +1; GaitSym 2014: −tension × velocity
    // Inputs of the balance for the current step.
    double m_length = 0, m_velocity = 0, m_dt = 0, m_lastlpe = -1;
    Balance m_state;
    double m_error = 0;
};

} // namespace gaitsym
