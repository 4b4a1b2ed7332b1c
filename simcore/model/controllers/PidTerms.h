// SPDX-License-Identifier: GPL-3.0-or-later
// PidTerms: the proportional-integral-derivative sum both controllers use.
#pragma once

#include "config/ModelDescription.h"

namespace gaitsym {

// Kp e + Ki ∫e dt + Kd de/dt, updating the integral and the previous error.
inline double pidOutput(const ControllerDescription &gains, double error, double dt,
                        double &integral, double &previousError)
{
    integral += error * dt;
    const double derivative = dt > 0 ? (error - previousError) / dt : 0;
    previousError = error;
    return gains.kp * error + gains.ki * integral + gains.kd * derivative;
}

} // namespace gaitsym
