// SPDX-License-Identifier: GPL-3.0-or-later
// TestModels: small models written inline, as raw strings, and helpers to load and run them.
#pragma once

#include "config/ModelDescription.h"
#include "sim/Simulation.h"

#include <QTest>

#include <initializer_list>
#include <memory>
#include <string>

namespace gaitsym::test {

// A GLOBAL element with the given gravity, step and extra attributes.
inline std::string globalElement(const std::string &extra = "",
                                 const std::string &gravity = "0 0 -9.81",
                                 const std::string &step = "1e-4",
                                 const std::string &fitness = "DistanceTravelled")
{
    return "<GLOBAL GravityVector=\"" + gravity + "\" IntegrationStepSize=\"" + step +
           "\" ERP=\"0.2\" CFM=\"1e-10\" ContactMaxCorrectingVel=\"100\" "
           "ContactSurfaceLayer=\"0.001\" AllowInternalCollisions=\"false\" BMR=\"0\" "
           "TimeLimit=\"0\" MechanicalEnergyLimit=\"0\" MetabolicEnergyLimit=\"0\" "
           "DistanceTravelledBodyID=\"Ball\" FitnessType=\"" + fitness + "\" " +
           extra + "/>\n";
}

// A set of corrections, for the tests that check a corrected number.
inline CorrectionSet correctionSet(std::initializer_list<Correction> list)
{
    CorrectionSet set;
    for (Correction c : list)
        set.add(c);
    return set;
}

inline std::string model(const std::string &body, const std::string &global = globalElement())
{
    return "<?xml version=\"1.0\"?>\n<GAITSYMODE>\n<IOCONTROL OldStyleInputs=\"false\"/>\n" +
           global + body + "</GAITSYMODE>\n";
}

inline ModelDescription parse(const std::string &text, const std::string &name = "test.xml")
{
    return parseModelText(text, name, ParseOptions());
}

// Parses and builds; fails the test with the diagnostics when the model has errors.
inline std::unique_ptr<Simulation> load(const std::string &text,
                                        const SimulationOptions &options = {})
{
    ModelDescription description = parse(text);
    if (description.diagnostics.hasErrors()) {
        qWarning("%s", description.diagnostics.formatAll().c_str());
        return nullptr;
    }
    return std::make_unique<Simulation>(description, options);
}

inline void run(Simulation &sim, long long steps)
{
    for (long long i = 0; i < steps; ++i)
        sim.step();
}

// Steps as the command line does (end checks before, aborts after each step), at most limit
// steps; returns the number of steps taken.
inline long long runToEnd(Simulation &sim, long long limit = 100000)
{
    long long n = 0;
    while (!sim.shouldQuit() && n < limit) {
        sim.step();
        ++n;
        if (sim.testForCatastrophe())
            break;
    }
    return n;
}

inline bool contains(const ModelDescription &d, const std::string &text)
{
    return d.diagnostics.formatAll().find(text) != std::string::npos;
}

} // namespace gaitsym::test
