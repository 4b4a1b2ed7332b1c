// SPDX-License-Identifier: GPL-3.0-or-later
// Muscle: the base of every MUSCLE type: a strap for the path, a contraction model for the
// tension, and the powers the energy accounting integrates.
#pragma once

#include "config/ModelDescription.h"
#include "model/straps/Strap.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gaitsym {

// Anything a DRIVER can drive (muscles and controllers).
class Drivable {
public:
    virtual ~Drivable() = default;
    virtual void setActivation(double activation, double dt) = 0;
};

class Muscle : public Drivable {
public:
    Muscle(const MuscleDescription &description, std::unique_ptr<Strap> strap);
    ~Muscle() override = default;

    const std::string &id() const { return m_description.id; }
    const MuscleDescription &description() const { return m_description; }
    Strap &strap() { return *m_strap; }
    const Strap &strap() const { return *m_strap; }

    // Once after the model is built: the strap at the start pose (and, for the elastic
    // models, slack lengths that depend on it).
    virtual void lateInitialise();
    // Computes the tension from the activation and the strap's current length and velocity
    // (of the previous step: the tension lags the geometry by one step, as in GaitSym 2014).
    void setActivation(double activation, double dt) override = 0;
    double tension() const { return m_tension; }
    virtual double activation() const = 0;
    // Mechanical power delivered by the muscle (positive while it shortens under tension).
    double mechanicalPower() const { return -m_tension * m_strap->velocity(); }
    virtual double metabolicPower() const = 0;
    // True once a driver or controller has set the activation (a muscle nobody drives makes no
    // force, passive elasticity included, as in GaitSym 2014).
    bool driven() const { return m_driven; }

    // Attributes a model-state file carries for this muscle's own state (name, value), beyond
    // the strap: e.g. tendon and fibre lengths and the activation of the elastic models.
    virtual std::vector<std::pair<std::string, std::string>> stateAttributes() const
    {
        return {};
    }

    virtual std::string dumpHeader() const = 0;
    virtual void dumpRow(std::string &row, double time) const = 0;

protected:
    MuscleDescription m_description;
    std::unique_ptr<Strap> m_strap;
    double m_tension = 0;
    bool m_driven = false;
};

// The muscle of the description's type, computing as GaitSym 2014 did except where a
// correction in force says otherwise.
std::unique_ptr<Muscle> createMuscle(const MuscleDescription &description,
                                     std::unique_ptr<Strap> strap,
                                     const CorrectionSet &corrections);

} // namespace gaitsym
