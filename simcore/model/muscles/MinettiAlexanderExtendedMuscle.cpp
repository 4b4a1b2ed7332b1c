// SPDX-License-Identifier: GPL-3.0-or-later
// MinettiAlexanderExtendedMuscle: the contractile element of Minetti & Alexander (1997,
// J. Theor. Biol. 186, 467-476, eq. 1-3) in series with a linear tendon and in parallel with a
// linear parallel elastic element, each step balanced against the previous fibre length.
//   Series:   Fse = ese·(lse − sse), ese = F0/(SerialStrainAtFmax·TendonLength)
//   Parallel: Fpe = epe·(lpe − spe) when lpe > spe, epe = F0/(ParallelStrainAtFmax·FibreLength)
//   Contractile: Fce = a·F0·f(v), f of MinettiAlexanderMuscle::forceVelocity,
//   v = −vce/VMax, vce = (lpe − lpe_previous)/dt;  balance Fse = Fce + Fpe, lse = L − lpe.
// Activation (He, Levine & Loeb 1991; Nagano & Gerritsen 2001, eq. A2):
//   da/dt = (u − a)·(u/τact + (1 − u)/τdeact), with a floor of 0.001.
// Without a parallel spring, GaitSym 2014 (and this class without the mae-first-step correction)
// leaves the previous fibre length at −1 m for the first step, whose fibre velocity is then
// (lpe + 1)/dt, and does not cap lengthening at VMax (behaviour notes 9.3).
#include "MinettiAlexanderExtendedMuscle.h"

#include "MinettiAlexanderMuscle.h"
#include "RootFinder.h"
#include "config/StringGrammar.h"
#include "io/Columns.h"

#include <algorithm>

namespace gaitsym {

MinettiAlexanderExtendedMuscle::MinettiAlexanderExtendedMuscle(const MuscleDescription &d,
                                                               std::unique_ptr<Strap> strap,
                                                               const CorrectionSet &corrections)
    : Muscle(d, std::move(strap)), m_f0(d.pca * d.forcePerUnitArea),
      m_vMax(d.fibreLength * d.vMaxFactor), m_k(d.activationK),
      m_forceVelocity(&MinettiAlexanderMuscle::forceVelocity) {
    // GaitSym 2014 sizes the tendon's stiffness with 1 mm when TendonLength <= 0 (even when the
    // slack length is later taken from the starting pose); kept for compatibility.
    const double tendonForStiffness = d.tendonLength > 0 ? d.tendonLength : 0.001;
    m_serialSlack = d.tendonLength;
    m_serialStiffness = d.savedSerialStiffness ? *d.savedSerialStiffness
                                               : m_f0 / (d.serialStrainAtFmax * tendonForStiffness);
    m_parallelSlack = d.fibreLength;
    m_parallelStiffness =
        d.parallelStrainAtFmax > 0 ? m_f0 / (d.parallelStrainAtFmax * d.fibreLength) : 0;
    if (d.initialFibreLength > 0)
        m_previousFibreLength = d.initialFibreLength;
    if (d.activationKinetics && d.startActivation)
        m_activation = *d.startActivation;
    if (m_parallelStiffness == 0 && !corrections.has(Correction::MaeFirstStep)) {
        m_firstStepFromMinusOne = true;
        m_forceVelocity = &MinettiAlexanderMuscle::forceVelocityUncappedLengthening;
    }
}

void MinettiAlexanderExtendedMuscle::lateInitialise() {
    Muscle::lateInitialise();
    const double length = m_strap->length();
    // TendonLength < 0: the tendon is at its slack length with the fibre at FibreLength in the
    // starting pose.
    if (m_serialSlack < 0)
        m_serialSlack = length - m_parallelSlack;
    if (m_previousFibreLength <= 0) {
        // The passive balance ese·(L − lpe − sse) = epe·(lpe − spe), i.e. the least strain energy.
        const double fibreIfTendonSlack = length - m_serialSlack;
        if (fibreIfTendonSlack <= m_parallelSlack || m_parallelStiffness == 0)
            m_previousFibreLength = fibreIfTendonSlack;
        else
            m_previousFibreLength =
                (m_parallelStiffness * m_parallelSlack + m_serialStiffness * fibreIfTendonSlack) /
                (m_parallelStiffness + m_serialStiffness);
    }
    m_fibreLength = m_previousFibreLength;
    m_serialLength = length - m_fibreLength;
    // GaitSym 2014 set the starting fibre length but not the previous one.
    if (m_firstStepFromMinusOne && m_description.initialFibreLength <= 0)
        m_previousFibreLength = -1;
}

void MinettiAlexanderExtendedMuscle::setActivation(double activation, double dt) {
    m_driven = true;
    m_stimulation = std::clamp(activation, 0.0, 1.0);
    if (m_description.activationKinetics) {
        const double t2 = 1 / deactivationTimeConstant;
        const double t1 = 1 / activationTimeConstant - t2;
        m_activation += (m_stimulation - m_activation) * (t1 * m_stimulation + t2) * dt;
        m_activation = std::max(m_activation, minimumActivation);
    } else {
        m_activation = m_stimulation;
    }

    const double length = m_strap->length();
    const double previous = m_previousFibreLength;
    auto contractileVelocity = [&](double lpe) { return dt > 0 ? (lpe - previous) / dt : 0.0; };
    auto parallel = [&](double lpe) {
        return lpe > m_parallelSlack ? m_parallelStiffness * (lpe - m_parallelSlack) : 0.0;
    };
    // The force imbalance Fse − Fpe − Fce; it falls strictly as lpe grows, so it has one root.
    auto imbalance = [&](double lpe) {
        const double fse = m_serialStiffness * (length - lpe - m_serialSlack);
        const double v = -contractileVelocity(lpe) / m_vMax;
        return fse - parallel(lpe) - m_activation * m_f0 * m_forceVelocity(v, m_k);
    };
    double lpe;
    const double tendonSlackFibre = length - m_serialSlack;
    if (dt <= 0) {
        lpe = previous; // no time to move: the fibre keeps its length
    } else if (imbalance(tendonSlackFibre) >= 0) {
        lpe = tendonSlackFibre;
    } else {
        // Below the shortest of these lengths the tendon pulls and neither the parallel element
        // nor the contractile element (shortening faster than VMax) does.
        const double low =
            std::min({tendonSlackFibre, m_parallelSlack, previous - m_vMax * dt}) - 1e-3;
        lpe = findRootBrent(imbalance, low, tendonSlackFibre, 1e-12);
    }
    m_fibreLength = lpe;
    m_serialLength = length - lpe;
    m_contractileVelocity = contractileVelocity(lpe);
    m_serialForce = std::max(m_serialStiffness * (m_serialLength - m_serialSlack), 0.0);
    m_parallelForce = parallel(lpe);
    m_contractileForce = std::max(m_serialForce - m_parallelForce, 0.0);
    m_previousFibreLength = lpe;
    m_tension = m_serialForce;
}

double MinettiAlexanderExtendedMuscle::metabolicPower() const {
    // Minetti & Alexander (1997) eq. 3 at the contractile element's speed.
    return m_activation * m_f0 * m_vMax *
           MinettiAlexanderMuscle::sigma(-m_contractileVelocity / m_vMax);
}

double MinettiAlexanderExtendedMuscle::serialElasticEnergy() const {
    const double x = m_serialLength - m_serialSlack;
    return x > 0 ? 0.5 * m_serialStiffness * x * x : 0;
}

double MinettiAlexanderExtendedMuscle::parallelElasticEnergy() const {
    const double x = m_fibreLength - m_parallelSlack;
    return x > 0 ? 0.5 * m_parallelStiffness * x * x : 0;
}

std::vector<std::pair<std::string, std::string>>
MinettiAlexanderExtendedMuscle::stateAttributes() const {
    // The next step balances against the previous fibre length; the activation is a state only
    // with kinetics. A stiffness sized with 1 mm would not follow from the resolved TendonLength.
    std::vector<std::pair<std::string, std::string>> a = {
        {"TendonLength", formatNumberExp(m_serialSlack)},
        {"InitialFibreLength", formatNumberExp(m_previousFibreLength)}};
    if (m_description.activationKinetics)
        a.emplace_back("StartActivation", formatNumberExp(m_activation));
    if (m_description.tendonLength <= 0 || m_description.savedSerialStiffness)
        a.emplace_back("SerialStiffness", formatNumberExp(m_serialStiffness));
    return a;
}

std::string MinettiAlexanderExtendedMuscle::dumpHeader() const {
    return "Time\tstim\tact\tspe\tepe\tsse\tese\tk\tvmax\tf0\tfce\tlpe\tfpe\tlse\tfse\tvce\tvse\t"
           "ense\tenpe\tpse\tppe\tpce\ttension\tlength\tvelocity\tPMECH\tPMET";
}

void MinettiAlexanderExtendedMuscle::dumpRow(std::string &row, double time) const {
    const double serialVelocity = m_strap->velocity() - m_contractileVelocity;
    for (double value : {time,
                         m_stimulation,
                         m_activation,
                         m_parallelSlack,
                         m_parallelStiffness,
                         m_serialSlack,
                         m_serialStiffness,
                         m_k,
                         m_vMax,
                         m_f0,
                         m_contractileForce,
                         m_fibreLength,
                         m_parallelForce,
                         m_serialLength,
                         m_serialForce,
                         m_contractileVelocity,
                         serialVelocity,
                         serialElasticEnergy(),
                         parallelElasticEnergy(),
                         -serialVelocity * m_serialForce,
                         -m_contractileVelocity * m_parallelForce,
                         -m_contractileVelocity * m_contractileForce,
                         m_tension,
                         m_strap->length(),
                         m_strap->velocity(),
                         m_strap->velocity() * m_tension,
                         metabolicPower()})
        appendNumber(row, value);
}

} // namespace gaitsym
