// SPDX-License-Identifier: GPL-3.0-or-later
// PIDMuscleLengthController: drives a muscle's activation so that its length follows the
// driver's value (a length relative to NominalLength).
#pragma once

#include "config/ModelDescription.h"
#include "model/muscles/Muscle.h"

namespace gaitsym {

class PIDMuscleLengthController : public Drivable {
public:
    PIDMuscleLengthController(const ControllerDescription &description, Muscle *muscle,
                              const CorrectionSet &corrections);
    const std::string &id() const { return m_description.id; }
    const ControllerDescription &description() const { return m_description; }
    Muscle *muscle() const { return m_muscle; }

    // The driver's value is the target length / NominalLength.
    void setActivation(double setpoint, double dt) override;

    // State carried by model-state files, so a continued run keeps its integrator.
    double integral() const { return m_integral; }
    double previousError() const { return m_previousError; }
    double activation() const { return m_activation; }
    bool started() const { return m_started; }
    double setpoint() const { return m_setpoint; }

private:
    ControllerDescription m_description;
    Muscle *m_muscle;
    double m_setpoint = 0;
    bool m_started = false;
    bool m_restartFromCurrentError = false; // pid-restart; GaitSym 2014 restarts from 0
    double m_integral = 0, m_previousError = 0, m_activation = 0;
};

} // namespace gaitsym
