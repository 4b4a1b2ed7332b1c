// SPDX-License-Identifier: GPL-3.0-or-later
// PIDTargetMatchController: drives a muscle's activation to reduce a data target's error.
#pragma once

#include "config/ModelDescription.h"
#include "model/datatargets/DataTarget.h"
#include "model/muscles/Muscle.h"

#include <functional>

namespace gaitsym {

class PIDTargetMatchController : public Drivable {
public:
    // `report` receives a run-time message (once per data target), for the user to see.
    PIDTargetMatchController(const ControllerDescription &description, Muscle *muscle,
                             DataTarget *target, std::function<double()> time,
                             const CorrectionSet &corrections,
                             std::function<void(const std::string &)> report);
    const std::string &id() const { return m_description.id; }
    Muscle *muscle() const { return m_muscle; }
    // The driver's value is the gain applied to the PID output.
    void setActivation(double gain, double dt) override;
    double activation() const { return m_activation; }
    // The error the controller acts on at `time`: GaitSym 2014's, against target value number
    // (int)time (0 past the list's end), or with pid-target-interpolated the error against the
    // targets interpolated at `time`.
    double error(double time) const { return (this->*m_error)(time); }

private:
    double errorAgainstValueNumber(double time) const;
    double errorAgainstInterpolated(double time) const;

    ControllerDescription m_description;
    Muscle *m_muscle;
    DataTarget *m_target;
    std::function<double()> m_time;
    std::function<void(const std::string &)> m_report;
    double (PIDTargetMatchController::*m_error)(double) const;
    bool m_restartFromCurrentError; // pid-restart
    bool m_started = false;
    double m_gain = 0;
    double m_integral = 0, m_previousError = 0, m_activation = 0;
};

} // namespace gaitsym
