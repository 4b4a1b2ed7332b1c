// SPDX-License-Identifier: GPL-3.0-or-later
// UmbergerGerritsenMartinMuscle: the Hill-type muscle and energy model of Umberger, Gerritsen
// & Martin (2003), with series and parallel elasticity and first-order activation dynamics.
#pragma once

#include "ElasticElement.h"
#include "Muscle.h"

namespace gaitsym {

class UmbergerGerritsenMartinMuscle : public Muscle {
public:
    UmbergerGerritsenMartinMuscle(const MuscleDescription &description,
                                  std::unique_ptr<Strap> strap, const CorrectionSet &corrections);
    void lateInitialise() override;
    void setActivation(double activation, double dt) override;
    double activation() const override { return m_activation; }
    double metabolicPower() const override;
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
    // TendonLength (resolved), InitialFibreLength (the integrated fibre length) and
    // StartActivation (the integrated activation).
    std::vector<std::pair<std::string, std::string>> stateAttributes() const override;

    // The energy rates of Umberger et al. (2003) per unit muscle mass (W/kg), before the
    // aerobic factor: activation/maintenance heat, shortening/lengthening heat and the
    // contractile element's mechanical work rate.
    struct EnergyRates {
        double activationMaintenance = 0, shorteningLengthening = 0, work = 0;
    };
    EnergyRates energyRates(double stimulation, double activation, double fibreLength,
                            double fibreVelocity, double isometricFraction,
                            double contractileForce) const;
    // Metabolic power (W) from those rates: (Ḣam + Ḣsl)·S + Ẇ (negative work only when
    // AllowReverseWork), times the mass.
    double metabolicPowerFrom(const EnergyRates &rates) const;
    // Normalised force-length curve, a parabola of half width Width (Nagano & Gerritsen 2001,
    // eq. A5): 1 − ((lce/lopt − 1)/Width)², at least 1e-5.
    double isometricFraction(double fibreLength) const;

    double maximumForce() const { return m_fmax; }
    double mass() const { return m_mass; }
    double fibreLength() const { return m_lce; }
    double fibreVelocity() const { return m_vce; }
    double contractileForce() const { return m_fce; }
    double serialForce() const { return m_tension; }
    double parallelForce() const { return m_tension - m_fce; }
    const ElasticElement &serialElement() const { return m_serial; }
    const ElasticElement &parallelElement() const { return m_parallel; }
    double activationMaintenanceCoefficient() const { return m_amh; }

private:
    double m_fmax, m_lopt, m_width, m_mass, m_vmaxFast;
    double m_fastTwitch; // proportion (0-1)
    // The fast fibres' share of the shortening heat: the proportion (ugm-heat), or GaitSym
    // 2014's proportion / 100.
    double m_shorteningFastShare;
    double m_arel, m_brel, m_tActivation, m_tDeactivation;
    double m_amh, m_vmaxSlow, m_shortSlow, m_shortFast, m_lengthening, m_aerobicFactor;
    ElasticElement m_serial, m_parallel;
    double m_stimulation = 0, m_activation = 0;
    double m_lce = 0, m_vce = 0, m_fce = 0, m_fiso = 1;
};

} // namespace gaitsym
