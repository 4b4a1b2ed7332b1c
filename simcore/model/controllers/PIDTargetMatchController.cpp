// SPDX-License-Identifier: GPL-3.0-or-later
// PIDTargetMatchController: output = Kp e + Ki ∫e dt + Kd de/dt; activation = previous
// activation − gain × output, in [0, 1] (behaviour notes 2.11), with the driver's value as the
// gain. As in GaitSym 2014 the integral and the previous error restart at 0 at the first step
// and whenever the gain changes (pid-restart: the previous error restarts at the current
// error), and the error e is taken against target value number (int)t, and is 0 past the end of
// the list (pid-target-interpolated: against the targets interpolated at t).
#include "PIDTargetMatchController.h"

#include "PidTerms.h"
#include "config/StringGrammar.h"

#include <algorithm>
#include <cmath>

namespace gaitsym {

PIDTargetMatchController::PIDTargetMatchController(
    const ControllerDescription &d, Muscle *muscle, DataTarget *target,
    std::function<double()> time, const CorrectionSet &corrections,
    std::function<void(const std::string &)> report)
    : m_description(d), m_muscle(muscle), m_target(target), m_time(std::move(time)),
      m_report(std::move(report)),
      m_error(corrections.has(Correction::PidTargetInterpolated)
                  ? &PIDTargetMatchController::errorAgainstInterpolated
                  : &PIDTargetMatchController::errorAgainstValueNumber),
      m_restartFromCurrentError(corrections.has(Correction::PidRestart))
{
}

double PIDTargetMatchController::errorAgainstInterpolated(double time) const
{
    return m_target->interpolatedError(time);
}

double PIDTargetMatchController::errorAgainstValueNumber(double time) const
{
    // GaitSym 2014's GetError(double) resolved to GetError(int): the value number is the time
    // truncated to a whole number.
    const size_t count = m_target->description().times.size();
    const double index = std::trunc(time); // as (int)t: −0.5 gives value number 0
    if (index >= 0 && index < double(count))
        return m_target->errorAt(size_t(index));
    if (m_target->claimOutOfRangeReport() && m_report)
        m_report("CONTROLLER \"" + m_description.id + "\": at t = " + formatNumber(time) +
                 " the data target \"" + m_target->id() + "\" has no value number " +
                 formatNumber(index) + " (it has " + std::to_string(count) +
                 "), so the error is 0 from here on, as in GaitSym 2014 (the correction "
                 "pid-target-interpolated takes the error against the interpolated targets)");
    return 0;
}

void PIDTargetMatchController::setActivation(double gain, double dt)
{
    const double error = (this->*m_error)(m_time());
    if (!m_started || gain != m_gain) {
        m_gain = gain;
        m_integral = 0;
        m_previousError = m_restartFromCurrentError ? error : 0.0;
    }
    m_started = true;
    const double output = pidOutput(m_description, error, dt, m_integral, m_previousError);
    m_activation = std::clamp(m_activation - gain * output, 0.0, 1.0);
    m_muscle->setActivation(m_activation, dt);
}

} // namespace gaitsym
