// SPDX-License-Identifier: GPL-3.0-or-later
// UmbergerGerritsenMartinMuscle: Umberger, B. R., Gerritsen, K. G. M. & Martin, P. E. (2003)
// A model of human muscle energy expenditure. Comput. Methods Biomech. Biomed. Eng. 6, 99-111,
// with the contractile element of Nagano & Gerritsen (2001) as in Umberger's Fortran (no
// pennation). The fibre length lce is a state integrated with explicit Euler:
//   Fse = kse·(L − lce − tendon)[²], Fpe = kpe·(lce − lopt)[²], Fce = Fse − Fpe, tension = Fse
//   fiso = 1 − ((lce/lopt − 1)/Width)² (≥ 1e-5)                       (N&G 2001, eq. A5)
//   arel = 0.1 + 0.4·FT, brel = arel·VMaxFactor                       (UGM 2003, eq. 1-2)
//   arel' = arel·a^−0.3 (·fiso when lce ≥ lopt)
//   concentric (Fce ≤ a·fiso·Fmax): vce = lopt·brel·(Fce − a·fiso·Fmax)/(Fce + arel'·a·Fmax)
//   eccentric: vce = lopt·brel·fiso·(1 − 1.5)(Fce − a·fiso·Fmax) /
//                    (2·(arel' + fiso)(Fce − 1.5·a·fiso·Fmax))         (N&G 2001, eq. A7-A8)
//   |vce| ≤ VMaxFactor·lopt;  da/dt = (u − a)(u/τact + (1 − u)/τdeact)  (UGM 2003, eq. 3-4)
#include "UmbergerGerritsenMartinMuscle.h"

#include "RootFinder.h"
#include "config/StringGrammar.h"
#include "io/Columns.h"

#include <algorithm>
#include <cmath>

namespace gaitsym {

namespace {
constexpr double eccentricForceAsymptote = 1.5; // Nagano & Gerritsen (2001): Fasympt
constexpr double eccentricSlopeFactor = 2.0;    // Nagano & Gerritsen (2001): Slopefactor
} // namespace

UmbergerGerritsenMartinMuscle::UmbergerGerritsenMartinMuscle(const MuscleDescription &d,
                                                             std::unique_ptr<Strap> strap,
                                                             const CorrectionSet &corrections)
    : Muscle(d, std::move(strap)), m_fmax(d.forcePerUnitArea * d.pca), m_lopt(d.fibreLength),
      m_width(d.width), m_mass(d.pca * d.fibreLength * d.muscleDensity), m_vmaxFast(d.vMaxFactor),
      m_fastTwitch(d.fastTwitchProportion) {
    const double ft = m_fastTwitch;
    const double percentFast = 100 * ft;
    m_arel = 0.1 + 0.4 * ft;      // eq. 1
    m_brel = m_arel * m_vmaxFast; // eq. 2
    // eq. 4 with the proportion, as GaitSym 2014 evaluates it (s).
    m_tActivation = 80e-3 - 0.47e-3 * ft;
    m_tDeactivation = 90e-3 - 0.56e-3 * ft;
    // Heat coefficients (W/kg) from the fibre-type percentage (eq. 5-7, Umberger's Fortran):
    // activation/maintenance 1.28·%FT + 25; shortening 4·25/vmax_ST for slow fibres and
    // 1·153/vmax_FT for fast ones, with vmax_ST = vmax_FT·0.05^0.3; lengthening 4× the slow.
    // GaitSym 2014 (without the ugm-heat correction) put the proportion where the paper has the
    // percentage: 1.28·FT + 25, and shortening heat weighted by 1 − FT/100 and FT/100.
    const bool percentage = corrections.has(Correction::UgmHeat);
    m_amh = 1.28 * (percentage ? percentFast : ft) + 25;
    m_shorteningFastShare = percentage ? ft : ft / 100;
    m_vmaxSlow = m_vmaxFast * std::pow(0.05, 0.3);
    m_shortSlow = 4 * 25 / m_vmaxSlow;
    m_shortFast = 153 / m_vmaxFast;
    m_lengthening = 4 * m_shortSlow;
    m_aerobicFactor = d.aerobic ? 1.5 : 1.0;

    m_parallel.model = d.parallelStrainModel;
    m_parallel.slackLength = m_lopt;
    if (d.parallelStrainAtFmax > 0)
        m_parallel.stiffness = ElasticElement::stiffnessFor(d.parallelStrainModel, m_fmax,
                                                            d.parallelStrainAtFmax, m_lopt);
    m_serial.model = d.serialStrainModel;
    m_serial.slackLength = d.tendonLength;
    m_lce = m_lopt;
    if (d.startActivation)
        m_activation = *d.startActivation;
}

void UmbergerGerritsenMartinMuscle::lateInitialise() {
    Muscle::lateInitialise();
    const double length = m_strap->length();
    // A TendonLength <= 0 is taken, as for the Minetti-Alexander models, as the tendon's slack
    // length with the fibre at its optimal length in the starting pose.
    if (m_serial.slackLength <= 0)
        m_serial.slackLength = length - m_lopt;
    m_serial.stiffness = ElasticElement::stiffnessFor(
        m_serial.model, m_fmax, m_description.serialStrainAtFmax, m_serial.slackLength);
    // Share any stretch between the tendon and the parallel element so that they balance,
    // unless the fibre length is given (InitialFibreLength, from a model-state file).
    const double fibreIfTendonSlack = length - m_serial.slackLength;
    if (m_description.initialFibreLength > 0) {
        m_lce = m_description.initialFibreLength;
    } else if (fibreIfTendonSlack <= m_lopt || m_parallel.stiffness == 0) {
        m_lce = fibreIfTendonSlack;
    } else {
        auto passive = [&](double lce) {
            return m_serial.force(length - lce) - m_parallel.force(lce);
        };
        m_lce = findRootBrent(passive, m_lopt, fibreIfTendonSlack, 1e-12);
    }
    m_lce = std::max(m_lce, 0.0);
    m_vce = 0;
    m_fiso = isometricFraction(m_lce);
}

double UmbergerGerritsenMartinMuscle::isometricFraction(double fibreLength) const {
    const double r = (fibreLength / m_lopt - 1) / m_width;
    return std::max(1 - r * r, 1e-5);
}

void UmbergerGerritsenMartinMuscle::setActivation(double activation, double dt) {
    m_driven = true;
    m_stimulation = std::clamp(activation, 1e-5, 1.0);
    const double t2 = 1 / m_tDeactivation;
    const double t1 = 1 / m_tActivation - t2;
    m_activation += (m_stimulation - m_activation) * (t1 * m_stimulation + t2) * dt;
    m_activation = std::max(m_activation, 1e-4);
    const double a = m_activation;

    // Forces from the current fibre length.
    const double fse = m_serial.force(m_strap->length() - m_lce);
    const double fpe = m_parallel.force(m_lce);
    m_tension = fse;
    m_fce = fse - fpe;
    m_fiso = isometricFraction(m_lce);

    // Fibre velocity from the inverted force-velocity relation.
    double arel = m_arel * std::pow(a, -0.3);
    if (m_lce >= m_lopt)
        arel *= m_fiso;
    const double isometric = a * m_fiso * m_fmax;
    const double speedLimit = m_vmaxFast * m_lopt;
    if (m_fce <= isometric) {
        const double num = m_brel * (m_fce - isometric) * m_lopt;
        const double den = m_fce + arel * a * m_fmax;
        m_vce = num >= 0 ? 0 : (den <= 0 ? -speedLimit : num / den);
    } else {
        const double num =
            m_brel * m_fiso * (isometric - m_fce) * (eccentricForceAsymptote - 1) * m_lopt;
        const double den =
            (arel + m_fiso) * (m_fce - isometric * eccentricForceAsymptote) * eccentricSlopeFactor;
        m_vce = num >= 0 ? 0 : (den >= 0 ? speedLimit : num / den);
    }
    m_vce = std::clamp(m_vce, -speedLimit, speedLimit);
    m_lce = std::max(m_lce + m_vce * dt, 0.0);
}

UmbergerGerritsenMartinMuscle::EnergyRates
UmbergerGerritsenMartinMuscle::energyRates(double u, double a, double lce, double vce, double fiso,
                                           double fce) const {
    // Umberger et al. (2003), eq. 10-18 in the form of Umberger's Fortran.
    const double lceRelative = lce / m_lopt;
    const double vceRelative = vce / m_lopt; // lopt/s, negative while shortening
    // The heat rises with the excitation and falls with the mean of it and the activation.
    const double ea = u > a ? u : 0.5 * (u + a);
    const double eamh = std::pow(ea, 0.6), eash = ea * ea;
    const bool longFibre = lceRelative > 1;
    const double lengthScale = longFibre ? fiso : 1.0;
    EnergyRates r;
    r.activationMaintenance = (longFibre ? 0.4 * m_amh + 0.6 * m_amh * fiso : m_amh) * eamh;
    const double fastFraction = m_shorteningFastShare;
    if (vceRelative <= 0) {
        const double slow = std::min(-m_shortSlow * vceRelative * lengthScale * eash,
                                     m_shortSlow * m_vmaxSlow * eash);
        const double fast = -m_shortFast * vceRelative * lengthScale * eash;
        r.shorteningLengthening = slow * (1 - fastFraction) + fast * fastFraction;
    } else {
        r.shorteningLengthening = m_lengthening * vceRelative * lengthScale * ea;
    }
    // The muscle's basal rate is the floor of the activation/maintenance heat.
    r.activationMaintenance = std::max(1.0, r.activationMaintenance);
    r.work = -vce * fce / m_mass;
    return r;
}

double UmbergerGerritsenMartinMuscle::metabolicPowerFrom(const EnergyRates &r) const {
    const double heat = (r.activationMaintenance + r.shorteningLengthening) * m_aerobicFactor;
    // Work done on the muscle (negative) is not recovered unless AllowReverseWork.
    const double work = (m_description.allowReverseWork || r.work > 0) ? r.work : 0.0;
    return (heat + work) * m_mass;
}

double UmbergerGerritsenMartinMuscle::metabolicPower() const {
    return metabolicPowerFrom(
        energyRates(m_stimulation, m_activation, m_lce, m_vce, m_fiso, m_fce));
}

std::vector<std::pair<std::string, std::string>>
UmbergerGerritsenMartinMuscle::stateAttributes() const {
    // The two states the model integrates; the fibre velocity is recomputed from the forces.
    return {{"TendonLength", formatNumberExp(m_serial.slackLength)},
            {"InitialFibreLength", formatNumberExp(m_lce)},
            {"StartActivation", formatNumberExp(m_activation)}};
}

std::string UmbergerGerritsenMartinMuscle::dumpHeader() const {
    return "Time\tstim\tact\tspe\tepe\tsse\tese\tfce\tlpe\tfpe\tlse\tfse\tvce\tvse\tense\tenpe\t"
           "pse\tppe\tpce\ttension\tlength\tvelocity\tPMECH\tPMET";
}

void UmbergerGerritsenMartinMuscle::dumpRow(std::string &row, double time) const {
    // As in GaitSym 2014, the epe and ese columns hold the elastic energies (like enpe, ense).
    const double length = m_strap->length();
    const double serialEnergy = m_serial.energy(length - m_lce);
    const double parallelEnergy = m_parallel.energy(m_lce);
    const double serialVelocity = m_strap->velocity() - m_vce;
    for (double value : {time,
                         m_stimulation,
                         m_activation,
                         m_parallel.slackLength,
                         parallelEnergy,
                         m_serial.slackLength,
                         serialEnergy,
                         m_fce,
                         m_lce,
                         parallelForce(),
                         length - m_lce,
                         m_tension,
                         m_vce,
                         serialVelocity,
                         serialEnergy,
                         parallelEnergy,
                         -serialVelocity * m_tension,
                         -m_vce * parallelForce(),
                         -m_vce * m_fce,
                         m_tension,
                         length,
                         m_strap->velocity(),
                         m_strap->velocity() * m_tension,
                         metabolicPower()})
        appendNumber(row, value);
}

} // namespace gaitsym
