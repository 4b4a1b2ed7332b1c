// SPDX-License-Identifier: GPL-3.0-or-later
// Parsers for DRIVER (Cyclic, Step, BoxCar, StackedBoxCar, Fixed) and CONTROLLER
// (PIDMuscleLength): what drives the muscles.
#include "ParseContext.h"
#include "StringGrammar.h"

namespace gaitsym {

namespace {

const MuscleDescription *findMuscle(const ModelDescription &m, const std::string &id)
{
    for (const auto &x : m.muscles)
        if (x.id == id)
            return &x;
    return nullptr;
}

const ControllerDescription *findController(const ModelDescription &m, const std::string &id)
{
    for (const auto &x : m.controllers)
        if (x.id == id)
            return &x;
    return nullptr;
}

bool parseRange(ElementReader &r, DriverDescription &d)
{
    auto v = r.numbers("DriverRange", 2, Need::Optional);
    if (!v)
        return !r.has("DriverRange");
    if ((*v)[0] > (*v)[1]) {
        r.error("DriverRange", "the minimum (first value) is above the maximum (second value)");
        return false;
    }
    d.range = std::make_pair((*v)[0], (*v)[1]);
    return true;
}

// DurationValuePairs "d0 v0 d1 v1 ...".
bool parsePairs(ElementReader &r, DriverDescription &d)
{
    auto v = r.numberList("DurationValuePairs", 2, Need::Required);
    if (!v)
        return false;
    if (v->size() % 2) {
        r.error("DurationValuePairs", "expected pairs of numbers (duration value ...), found " +
                                          std::to_string(v->size()) + " numbers");
        return false;
    }
    for (size_t i = 0; i < v->size(); i += 2) {
        d.durations.push_back((*v)[i]);
        d.values.push_back((*v)[i + 1]);
    }
    return true;
}

} // namespace

void parseDriver(ParseContext &ctx, ElementReader &r, size_t elementIndex)
{
    if (!ctx.registerId(r, "DRIVER"))
        return;
    DriverDescription d;
    d.id = r.id();
    d.location = r.location();
    d.elementIndex = elementIndex;
    auto type = r.text("Type", Need::Required);
    if (!type)
        return;
    d.typeName = trim(*type);
    static const std::pair<const char *, DriverType> types[] = {
        {"Cyclic", DriverType::Cyclic},
        {"Step", DriverType::Step},
        {"BoxCar", DriverType::BoxCar},
        {"StackedBoxCar", DriverType::StackedBoxCar},
        {"Fixed", DriverType::Fixed}};
    bool known = false;
    for (const auto &[name, value] : types)
        if (d.typeName == name) {
            d.type = value;
            known = true;
        }
    if (!known) {
        r.error("Type", "unknown driver type \"" + d.typeName +
                            "\": expected Cyclic, Step, BoxCar, StackedBoxCar or Fixed");
        return;
    }

    // The target: an earlier MUSCLE or CONTROLLER ("Target", or "TargetID" as GaitSym 2014
    // also accepted).
    const std::string targetAttribute = r.has("Target") ? "Target" : "TargetID";
    auto target = r.text(targetAttribute, Need::Required);
    if (!target)
        return;
    d.targetID = trim(*target);
    if (findMuscle(ctx.model, d.targetID)) {
        d.targetIsController = false;
    } else if (findController(ctx.model, d.targetID)) {
        d.targetIsController = true;
    } else {
        r.error(targetAttribute, "no earlier MUSCLE or CONTROLLER has the ID \"" + d.targetID +
                                     "\": a driver's target must be defined before it");
        return;
    }

    bool ok = true;
    switch (d.type) {
    case DriverType::Cyclic: {
        ok = parsePairs(r, d) && parseRange(r, d);
        for (double duration : d.durations)
            if (ok && duration <= 0) {
                r.error("DurationValuePairs", "every duration must be greater than zero, found " +
                                                  formatNumber(duration));
                ok = false;
            }
        if (auto v = r.number("PhaseDelay", Need::Optional)) {
            if (*v < 0 || *v > 1) {
                r.error("PhaseDelay", "expected a fraction of the cycle between 0 and 1");
                ok = false;
            }
            d.phaseDelay = *v;
        }
        if (auto v = r.boolean("LinearInterpolation", Need::Optional))
            d.linearInterpolation = *v;
        break;
    }
    case DriverType::Step: {
        ok = parsePairs(r, d) && parseRange(r, d);
        for (size_t i = 1; ok && i < d.durations.size(); ++i)
            if (d.durations[i] <= d.durations[i - 1]) {
                r.error("DurationValuePairs",
                        "Step driver times must increase: time " + formatNumber(d.durations[i]) +
                            " follows " + formatNumber(d.durations[i - 1]));
                ok = false;
            }
        if (auto v = r.boolean("LinearInterpolation", Need::Optional))
            d.linearInterpolation = *v;
        break;
    }
    case DriverType::BoxCar: {
        auto cycle = r.positiveNumber("CycleTime", Need::Required);
        auto delay = r.number("Delay", Need::Required);
        auto width = r.number("Width", Need::Required);
        auto height = r.number("Height", Need::Required);
        ok = cycle && delay && width && height && parseRange(r, d);
        if (ok) {
            d.cycleTime = *cycle;
            d.delay = *delay;
            d.width = *width;
            d.height = *height;
            if (d.delay < 0 || d.delay > 1 || d.width < 0 || d.width > 1) {
                r.error(d.delay < 0 || d.delay > 1 ? "Delay" : "Width",
                        "expected a fraction of the cycle between 0 and 1");
                ok = false;
            }
        }
        break;
    }
    case DriverType::StackedBoxCar: {
        auto size = r.integer("StackSize", Need::Required);
        if (!size || *size < 1) {
            if (size)
                r.error("StackSize", "expected at least one box car");
            return;
        }
        auto list = [&](const char *name, std::vector<double> &out) {
            auto v = r.numberList(name, 1, Need::Required);
            if (!v)
                return false;
            if (int(v->size()) != *size) {
                r.error(name, "expected StackSize (" + std::to_string(*size) + ") numbers, found " +
                                  std::to_string(v->size()));
                return false;
            }
            out = *v;
            return true;
        };
        ok = list("CycleTimes", d.cycleTimes);
        ok = list("Delays", d.delays) && ok;
        ok = list("Widths", d.widths) && ok;
        ok = list("Heights", d.heights) && ok;
        ok = parseRange(r, d) && ok;
        for (double c : d.cycleTimes)
            if (ok && c <= 0) {
                r.error("CycleTimes", "every cycle time must be greater than zero");
                ok = false;
            }
        break;
    }
    case DriverType::Fixed: {
        auto v = r.number("Value", Need::Required);
        if (!v)
            return;
        d.value = *v;
        if (r.has("DriverRange"))
            r.warning("DriverRange", "has no effect on a Fixed driver");
        break;
    }
    }
    if (ok)
        ctx.model.drivers.push_back(std::move(d));
}

void parseController(ParseContext &ctx, ElementReader &r, size_t elementIndex)
{
    if (!ctx.registerId(r, "CONTROLLER"))
        return;
    ControllerDescription c;
    c.id = r.id();
    c.location = r.location();
    c.elementIndex = elementIndex;
    auto type = r.text("Type", Need::Required);
    if (!type)
        return;
    const std::string t = trim(*type);
    if (t == "PIDTargetMatch")
        c.type = ControllerType::PIDTargetMatch;
    else if (t != "PIDMuscleLength") {
        r.error("Type", "unknown controller type \"" + t +
                            "\": expected PIDMuscleLength or PIDTargetMatch");
        return;
    }
    auto muscle = r.text("MuscleID", Need::Required);
    if (!muscle)
        return;
    c.muscleID = trim(*muscle);
    if (!findMuscle(ctx.model, c.muscleID)) {
        r.error("MuscleID", "no earlier MUSCLE has the ID \"" + c.muscleID + "\"");
        return;
    }
    std::optional<double> nominal = 1.0;
    if (c.type == ControllerType::PIDMuscleLength) {
        nominal = r.positiveNumber("NominalLength", Need::Required);
    } else {
        auto target = r.text("DataTargetID", Need::Required);
        if (!target)
            return;
        c.dataTargetID = trim(*target);
        bool found = false;
        for (const auto &dt : ctx.model.dataTargets)
            found = found || dt.id == c.dataTargetID;
        if (!found) {
            r.error("DataTargetID", "no earlier DATATARGET has the ID \"" + c.dataTargetID + "\"");
            return;
        }
    }
    auto kp = r.number("Kp", Need::Required);
    auto ki = r.number("Ki", Need::Required);
    auto kd = r.number("Kd", Need::Required);
    if (!nominal || !kp || !ki || !kd)
        return;
    c.nominalLength = *nominal;
    c.kp = *kp;
    c.ki = *ki;
    c.kd = *kd;
    // The integrator state of a model-state file.
    c.savedSetpoint = r.number("Setpoint", Need::Optional);
    c.savedIntegral = r.number("Integral", Need::Optional);
    c.savedPreviousError = r.number("PreviousError", Need::Optional);
    c.savedActivation = r.number("Activation", Need::Optional);
    ctx.model.controllers.push_back(std::move(c));
}

} // namespace gaitsym
