// SPDX-License-Identifier: GPL-3.0-or-later
// CorrectionNotes: which elements use a computation that a correction would change.
#include "CorrectionNotes.h"

#include <functional>

namespace gaitsym {

void noteCorrection(ModelDescription &model, Correction correction, const SourceLocation &where,
                    const std::string &element, const std::string &id,
                    const std::string &attribute, size_t count)
{
    const CorrectionInfo &info = correctionInfo(correction);
    std::string message = std::string("GaitSym 2014's computation is used: ") + info.gaitsym2014;
    if (count > 1)
        message += " (" + std::to_string(count) + " elements; this is the first)";
    message += ". The correction " + std::string(info.name) + " (GLOBAL Corrections or " +
               "--corrections) gives instead: " + info.corrected;
    model.diagnostics.note(where, element, id, attribute, message);
}

namespace {

// Notes `correction` when it is not in force and some element satisfies `uses`, citing the first.
template <typename Description, typename Uses>
void noteFirst(ModelDescription &model, Correction correction,
               const std::vector<Description> &elements, const char *elementName,
               const std::string &attribute, Uses uses)
{
    if (model.corrections.has(correction))
        return;
    const Description *first = nullptr;
    size_t count = 0;
    for (const auto &e : elements)
        if (uses(e)) {
            first = first ? first : &e;
            ++count;
        }
    if (first)
        noteCorrection(model, correction, first->location, elementName, first->id, attribute,
                       count);
}

void noteMuscles(ModelDescription &model, Correction correction, const std::string &attribute,
                 const std::function<bool(const MuscleDescription &)> &uses)
{
    noteFirst(model, correction, model.muscles, "MUSCLE", attribute, uses);
}

void noteControllers(ModelDescription &model, Correction correction,
                     const std::function<bool(const ControllerDescription &)> &uses)
{
    noteFirst(model, correction, model.controllers, "CONTROLLER", "", uses);
}

bool isComplete(const MuscleDescription &m)
{
    return m.type == MuscleType::MinettiAlexanderComplete;
}

} // namespace

void noteCorrections(ModelDescription &model)
{
    noteMuscles(model, Correction::MacStartFibre, "InitialFibreLength",
                [](const MuscleDescription &m) { return isComplete(m) && m.initialFibreLength <= 0; });
    noteMuscles(model, Correction::MacPmechSign, "", isComplete);
    noteMuscles(model, Correction::MaeFirstStep, "ParallelStrainAtFmax",
                [](const MuscleDescription &m) {
                    return m.type == MuscleType::MinettiAlexanderExtended &&
                           m.parallelStrainAtFmax <= 0 && m.initialFibreLength <= 0;
                });
    // With no fast-twitch fibres the proportion and the percentage agree.
    noteMuscles(model, Correction::UgmHeat, "FastTwitchProportion", [](const MuscleDescription &m) {
        return m.type == MuscleType::UmbergerGerritsenMartin && m.fastTwitchProportion != 0;
    });
    noteControllers(model, Correction::PidRestart, [](const ControllerDescription &) { return true; });
    noteControllers(model, Correction::PidTargetInterpolated, [](const ControllerDescription &c) {
        return c.type == ControllerType::PIDTargetMatch;
    });
    noteMuscles(model, Correction::WrapReaction, "", [](const MuscleDescription &m) {
        return m.strap.type == StrapType::CylinderWrap;
    });
    noteMuscles(model, Correction::MacSerialStrain, "SerialStrainModel",
                [](const MuscleDescription &m) {
                    return isComplete(m) && m.serialStrainModel != m.parallelStrainModel;
                });
}

} // namespace gaitsym
