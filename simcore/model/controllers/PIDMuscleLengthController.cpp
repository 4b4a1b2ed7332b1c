// SPDX-License-Identifier: GPL-3.0-or-later
// PIDMuscleLengthController: error = setpoint − length / NominalLength;
// output = Kp e + Ki ∫e dt + Kd de/dt; activation = previous activation − output, in [0, 1].
// The integral and the previous error restart whenever the setpoint changes, and at the first
// step. As in GaitSym 2014 the previous error restarts at 0, so the derivative term kicks by
// Kd·e/dt on that step; with the pid-restart correction it restarts at the current error.
#include "PIDMuscleLengthController.h"

#include "PidTerms.h"

#include <algorithm>

namespace gaitsym {

PIDMuscleLengthController::PIDMuscleLengthController(const ControllerDescription &d,
                                                     Muscle *muscle,
                                                     const CorrectionSet &corrections)
    : m_description(d), m_muscle(muscle),
      m_restartFromCurrentError(corrections.has(Correction::PidRestart))
{
    if (d.savedSetpoint) {
        m_started = true;
        m_setpoint = *d.savedSetpoint;
        m_integral = d.savedIntegral.value_or(0);
        m_previousError = d.savedPreviousError.value_or(0);
        m_activation = d.savedActivation.value_or(0);
    }
}

void PIDMuscleLengthController::setActivation(double setpoint, double dt)
{
    const double error = setpoint - m_muscle->strap().length() / m_description.nominalLength;
    if (!m_started || setpoint != m_setpoint) {
        m_setpoint = setpoint;
        m_integral = 0;
        m_previousError = m_restartFromCurrentError ? error : 0.0;
        m_started = true;
    }
    const double output = pidOutput(m_description, error, dt, m_integral, m_previousError);
    m_activation = std::clamp(m_activation - output, 0.0, 1.0);
    m_muscle->setActivation(m_activation, dt);
}

} // namespace gaitsym
