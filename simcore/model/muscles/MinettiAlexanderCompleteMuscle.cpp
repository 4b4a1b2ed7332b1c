// SPDX-License-Identifier: GPL-3.0-or-later
// MinettiAlexanderCompleteMuscle: Minetti & Alexander (1997, J. Theor. Biol. 186, 467-476)
// contractile element with GaitSym's extensions, solved numerically each step:
//   f0 = Fmax·(1 − 4(lpe/FibreLength − 1)²/Width)                     (force-length, ≥ 0)
//   Fce = a·f0·f(v), v = −vce/VMax in [−1, 1], f of eq. 1-2 (MinettiAlexanderMuscle)
//   Fpe = kpe·x or kpe·x² (+ dpe·vce),  Fse = kse·x or kse·x² (+ dse·vse), each ≥ 0 and 0 when
//   slack; the serial element uses ParallelStrainModel as in GaitSym 2014 (SerialStrainModel
//   with the mac-serial-strain correction).
//   dse = Fmax/(SerialStrainRateAtFmax·TendonLength), dpe likewise with FibreLength.
//   vce = (lpe − lpe_previous)/dt, vse = dL/dt − vce; balance Fce = Fse − Fpe, lse = L − lpe,
//   solved with Brent's method after a bracketing search outward from the previous lpe.
// Without InitialFibreLength the fibre starts, as in GaitSym 2014, halfway between its shortest
// and longest lengths (mac-start-fibre: where the passive forces balance). The dump's PMECH is
// −tension × velocity as in GaitSym 2014 (mac-pmech-sign: velocity × tension).
// Activation: He, Levine & Loeb (1991) first order (Nagano & Gerritsen 2001, eq. A2) with
// τ = A + B·FastTwitchProportion, or a linear rate limit (ActivationRate).
#include "MinettiAlexanderCompleteMuscle.h"

#include "MinettiAlexanderMuscle.h"
#include "RootFinder.h"
#include "config/StringGrammar.h"
#include "io/Columns.h"

#include <algorithm>
#include <cmath>

namespace gaitsym {

MinettiAlexanderCompleteMuscle::MinettiAlexanderCompleteMuscle(const MuscleDescription &d,
                                                               std::unique_ptr<Strap> strap,
                                                               const CorrectionSet &corrections)
    : Muscle(d, std::move(strap)), m_fmax(d.pca * d.forcePerUnitArea),
      m_vMax(d.fibreLength * d.vMaxFactor), m_k(d.activationK), m_width(d.width) {
    m_serial.model = corrections.has(Correction::MacSerialStrain) ? d.serialStrainModel
                                                                  : d.parallelStrainModel;
    m_startAtRest = corrections.has(Correction::MacStartFibre);
    m_pmechSign = corrections.has(Correction::MacPmechSign) ? 1 : -1;
    m_serial.slackLength = d.tendonLength;
    m_parallel.model = d.parallelStrainModel;
    m_parallel.slackLength = d.fibreLength;
    if (d.parallelStrainAtFmax > 0)
        m_parallel.stiffness = ElasticElement::stiffnessFor(d.parallelStrainModel, m_fmax,
                                                            d.parallelStrainAtFmax, d.fibreLength);
    if (d.parallelStrainRateAtFmax > 0)
        m_parallelDamping = m_fmax / (d.parallelStrainRateAtFmax * d.fibreLength);
    if (d.activationKinetics) {
        m_tActivation = d.tActivationA + d.tActivationB * d.fastTwitchProportion;
        m_tDeactivation = d.tDeactivationA + d.tDeactivationB * d.fastTwitchProportion;
    }
    if (d.startActivation) {
        if (*d.startActivation == -1)
            m_alphaFromFirstStimulation = true;
        else
            m_alpha = *d.startActivation;
    }
    if (d.initialFibreLength > 0)
        m_lastlpe = d.initialFibreLength;
}

void MinettiAlexanderCompleteMuscle::lateInitialise() {
    Muscle::lateInitialise();
    m_length = m_strap->length();
    // TendonLength -1 (any negative value here): the tendon is slack with the fibre at its
    // optimal length in the starting pose, and its stiffness follows from that length.
    if (m_serial.slackLength < 0)
        m_serial.slackLength = m_length - m_parallel.slackLength;
    m_serial.stiffness = ElasticElement::stiffnessFor(
        m_serial.model, m_fmax, m_description.serialStrainAtFmax, m_serial.slackLength);
    if (m_description.serialStrainRateAtFmax > 0)
        m_serialDamping = m_fmax / (m_description.serialStrainRateAtFmax * m_serial.slackLength);
    if (m_lastlpe <= 0)
        m_lastlpe = m_startAtRest ? restingFibreLength(m_length) : midpointFibreLength(m_length);
    m_state = Balance();
    m_state.lpe = m_lastlpe;
    m_state.lse = m_length - m_lastlpe;
}

double MinettiAlexanderCompleteMuscle::restingFibreLength(double length) const {
    // The least strain energy: the passive elements' forces balance (the fibre takes up all
    // the slack when the parallel element is slack or absent).
    const double fibreIfTendonSlack = std::max(length - m_serial.slackLength, 0.0);
    if (m_parallel.stiffness == 0 || fibreIfTendonSlack <= m_parallel.slackLength)
        return fibreIfTendonSlack;
    auto passive = [&](double lpe) { return m_serial.force(length - lpe) - m_parallel.force(lpe); };
    return findRootBrent(passive, m_parallel.slackLength, fibreIfTendonSlack, 1e-12);
}

double MinettiAlexanderCompleteMuscle::midpointFibreLength(double length) const {
    const double shortest = std::max(m_parallel.slackLength * (1 - m_width / 2), 0.0);
    const double longest = std::max(length - m_serial.slackLength, shortest);
    return (shortest + longest) / 2;
}

double MinettiAlexanderCompleteMuscle::isometricForce(double lpe) const {
    const double r = lpe / m_parallel.slackLength - 1;
    return std::max(m_fmax * (1 - 4 * r * r / m_width), 0.0);
}

MinettiAlexanderCompleteMuscle::Balance MinettiAlexanderCompleteMuscle::evaluate(double lpe) const {
    Balance b;
    b.lpe = lpe;
    b.lse = m_length - lpe;
    b.vce = m_dt > 0 ? (lpe - m_lastlpe) / m_dt : 0;
    b.vse = m_velocity - b.vce;
    // Damped springs that only pull: the damping adds while lengthening.
    if (lpe > m_parallel.slackLength)
        b.fpe = std::max(m_parallel.force(lpe) + m_parallelDamping * b.vce, 0.0);
    if (b.lse > m_serial.slackLength)
        b.fse = std::max(m_serial.force(b.lse) + m_serialDamping * b.vse, 0.0);
    b.targetFce = b.fse - b.fpe;
    b.f0 = isometricForce(lpe);
    b.fce = m_alpha * b.f0 * MinettiAlexanderMuscle::forceVelocity(-b.vce / m_vMax, m_k);
    return b;
}

void MinettiAlexanderCompleteMuscle::setActivation(double activation, double dt) {
    m_driven = true;
    m_stimulation = std::clamp(activation, minimumStimulation, 1.0);
    if (m_alphaFromFirstStimulation) {
        m_alphaFromFirstStimulation = false;
        m_alpha = m_stimulation;
    } else if (m_description.activationKinetics) {
        const double t2 = 1 / m_tDeactivation;
        const double t1 = 1 / m_tActivation - t2;
        m_alpha += (m_stimulation - m_alpha) * (t1 * m_stimulation + t2) * dt;
    } else if (m_description.activationRate) {
        const double change = *m_description.activationRate * dt;
        m_alpha = m_stimulation > m_alpha ? std::min(m_alpha + change, m_stimulation)
                                          : std::max(m_alpha - change, m_stimulation);
    } else {
        m_alpha = m_stimulation;
    }

    m_length = m_strap->length();
    m_velocity = m_strap->velocity();
    m_dt = dt;
    const double minimumFibre = std::max(m_parallel.slackLength * (1 - m_width / 2), 0.0);
    if (m_length <= m_serial.slackLength + minimumFibre) {
        // Too short to carry any force.
        m_state = Balance();
        m_state.lpe = minimumFibre;
        m_state.lse = m_serial.slackLength;
        m_error = 0;
        m_lastlpe = minimumFibre;
    } else if (m_serial.stiffness == 0) {
        m_state = evaluate(m_length - m_serial.slackLength);
        m_error = m_state.error();
        m_lastlpe = m_state.lpe;
    } else {
        auto error = [&](double lpe) { return evaluate(lpe).error(); };
        const double estimate = std::clamp(m_lastlpe, 0.0, m_length);
        const double errorAtEstimate = error(estimate);
        double solution = estimate;
        if (std::abs(errorAtEstimate) > tolerance) {
            // Step outward from the estimate in both directions, 1% of the length at a time,
            // until the error changes sign.
            const int steps = 100;
            const double increment = m_length / steps;
            bool bracketed = false;
            double a = estimate, b = estimate;
            for (int i = 1; i <= steps && !bracketed; ++i) {
                const double high = std::min(estimate + i * increment, m_length);
                const double low = std::max(estimate - i * increment, 0.0);
                if (std::signbit(error(high)) != std::signbit(errorAtEstimate)) {
                    a = estimate + (i - 1) * increment;
                    b = high;
                    bracketed = true;
                } else if (std::signbit(error(low)) != std::signbit(errorAtEstimate)) {
                    a = estimate - (i - 1) * increment;
                    b = low;
                    bracketed = true;
                } else if (high >= m_length && low <= 0) {
                    break;
                }
            }
            // Without a bracket (no consistent state) the estimate stands, as in GaitSym 2014.
            if (bracketed)
                solution = findRootBrent(error, a, b, tolerance);
        }
        m_state = evaluate(solution);
        m_error = m_state.error();
        m_lastlpe = solution;
    }
    m_tension = m_state.fse;
}

double MinettiAlexanderCompleteMuscle::metabolicPower() const {
    // Minetti & Alexander (1997) eq. 3 with the length-corrected isometric force.
    return m_alpha * m_state.f0 * m_vMax * MinettiAlexanderMuscle::sigma(-m_state.vce / m_vMax);
}

std::vector<std::pair<std::string, std::string>>
MinettiAlexanderCompleteMuscle::stateAttributes() const {
    // The stiffness and damping of the tendon follow from the resolved slack length; the next
    // balance starts from, and takes the fibre velocity against, the last fibre length. Before
    // the first step a StartActivation of -1 (take the first stimulation) still stands.
    return {{"TendonLength", formatNumberExp(m_serial.slackLength)},
            {"InitialFibreLength", formatNumberExp(m_lastlpe)},
            {"StartActivation", m_alphaFromFirstStimulation ? std::string("-1")
                                                            : formatNumberExp(m_alpha)}};
}

std::string MinettiAlexanderCompleteMuscle::dumpHeader() const {
    return "Time\tm_"
           "Stim\talpha\tlen\tv\tlastlpe\tfce\tlpe\tfpe\tlse\tfse\tvce\tvse\ttargetFce\tf0\t"
           "err\tESE\tEPE\tPSE\tPPE\tPCE\ttension\tlength\tvelocity\tPMECH\tPMET";
}

void MinettiAlexanderCompleteMuscle::dumpRow(std::string &row, double time) const {
    const Balance &s = m_state;
    for (double value : {time,
                         m_stimulation,
                         m_alpha,
                         m_length,
                         m_velocity,
                         m_lastlpe,
                         s.fce,
                         s.lpe,
                         s.fpe,
                         s.lse,
                         s.fse,
                         s.vce,
                         s.vse,
                         s.targetFce,
                         s.f0,
                         m_error,
                         serialElasticEnergy(),
                         parallelElasticEnergy(),
                         -s.vse * s.fse,
                         -s.vce * s.fpe,
                         -s.vce * s.fce,
                         m_tension,
                         m_strap->length(),
                         m_strap->velocity(),
                         m_pmechSign * (m_strap->velocity() * m_tension),
                         metabolicPower()})
        appendNumber(row, value);
}

} // namespace gaitsym
