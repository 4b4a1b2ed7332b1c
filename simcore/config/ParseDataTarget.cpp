// SPDX-License-Identifier: GPL-3.0-or-later
// Parser for DATATARGET: Scalar, Vector and Quaternion targets a run is scored against.
#include "ParseContext.h"
#include "StringGrammar.h"

namespace gaitsym {

namespace {

struct DataTypeName {
    const char *name;
    DataType type;
};
const DataTypeName kDataTypes[] = {
    {"XP", DataType::XP},       {"YP", DataType::YP},       {"ZP", DataType::ZP},
    {"Q0", DataType::Q0},       {"Q1", DataType::Q1},       {"Q2", DataType::Q2},
    {"Q3", DataType::Q3},       {"XV", DataType::XV},       {"YV", DataType::YV},
    {"ZV", DataType::ZV},       {"XRV", DataType::XRV},     {"YRV", DataType::YRV},
    {"ZRV", DataType::ZRV},     {"Angle", DataType::Angle},
    {"MetabolicEnergy", DataType::MetabolicEnergy},
    {"MechanicalEnergy", DataType::MechanicalEnergy}};

bool isPosition(DataType t) { return t == DataType::XP || t == DataType::YP || t == DataType::ZP; }
bool isOrientation(DataType t)
{
    return t == DataType::Q0 || t == DataType::Q1 || t == DataType::Q2 || t == DataType::Q3;
}
bool isLinearVelocity(DataType t)
{
    return t == DataType::XV || t == DataType::YV || t == DataType::ZV;
}

// The first of BODY, JOINT, GEOM, REPORTER with the ID (the project's look-up order).
TargetKind findTarget(const ModelDescription &m, const std::string &id, const JointDescription **joint,
                      const ReporterDescription **reporter)
{
    if (m.findBody(id))
        return TargetKind::Body;
    for (const auto &j : m.joints)
        if (j.id == id) {
            *joint = &j;
            return TargetKind::Joint;
        }
    for (const auto &g : m.geoms)
        if (g.id == id)
            return TargetKind::Geom;
    for (const auto &r : m.reporters)
        if (r.id == id) {
            *reporter = &r;
            return TargetKind::Reporter;
        }
    return TargetKind::None;
}

} // namespace

void parseDataTarget(ParseContext &ctx, ElementReader &r, size_t elementIndex)
{
    if (!ctx.registerId(r, "DATATARGET"))
        return;
    DataTargetDescription d;
    d.id = r.id();
    d.location = r.location();
    d.elementIndex = elementIndex;
    if (auto type = r.text("Type", Need::Optional)) {
        const std::string t = trim(*type);
        if (t == "Scalar")
            d.type = DataTargetType::Scalar;
        else if (t == "Vector")
            d.type = DataTargetType::Vector;
        else if (t == "Quaternion")
            d.type = DataTargetType::Quaternion;
        else {
            r.error("Type", "unknown data target type \"" + t +
                                "\": expected Scalar, Vector or Quaternion");
            return;
        }
    }
    if (auto v = r.number("Intercept", Need::Optional))
        d.intercept = *v;
    if (auto v = r.number("Slope", Need::Optional))
        d.slope = *v;
    if (auto v = r.text("MatchType", Need::Optional)) {
        const std::string m = trim(*v);
        if (m == "Square")
            d.square = true;
        else if (m != "Linear") {
            r.error("MatchType", "unknown match type \"" + m + "\": expected Linear or Square");
            return;
        }
    }
    if (auto v = r.number("AbortThreshold", Need::Optional))
        d.abortThreshold = *v;
    if (auto v = r.boolean("Visible", Need::Optional))
        d.visible = *v;

    if (d.type == DataTargetType::Scalar) {
        auto t = r.text("DataType", Need::Required);
        if (!t)
            return;
        bool known = false;
        for (const auto &x : kDataTypes)
            if (trim(*t) == x.name) {
                d.dataType = x.type;
                known = true;
            }
        if (!known) {
            r.error("DataType", "unknown DataType \"" + trim(*t) +
                                    "\": expected XP, YP, ZP, Q0-Q3, XV, YV, ZV, XRV, YRV, ZRV, "
                                    "Angle, MetabolicEnergy or MechanicalEnergy");
            return;
        }
    }

    // The target element: not needed for the energy types.
    const bool energy = d.type == DataTargetType::Scalar &&
                        (d.dataType == DataType::MetabolicEnergy ||
                         d.dataType == DataType::MechanicalEnergy);
    const std::string targetAttribute = r.has("Target") ? "Target" : "TargetID";
    const JointDescription *joint = nullptr;
    const ReporterDescription *reporter = nullptr;
    if (!energy) {
        auto target = r.text(targetAttribute, Need::Required);
        if (!target)
            return;
        d.targetID = trim(*target);
        d.targetKind = findTarget(ctx.model, d.targetID, &joint, &reporter);
        if (d.targetKind == TargetKind::None) {
            r.error(targetAttribute, "no earlier BODY, JOINT, GEOM or REPORTER has the ID \"" +
                                         d.targetID + "\"");
            return;
        }
        // Which quantities each kind of element can supply.
        bool ok = true;
        const DataType dt = d.dataType;
        const bool positionReporter =
            reporter && reporter->type != ReporterType::Torque;
        const bool anchored = joint && (joint->type == JointType::Hinge ||
                                        joint->type == JointType::Ball ||
                                        joint->type == JointType::Universal);
        switch (d.type) {
        case DataTargetType::Scalar:
            switch (d.targetKind) {
            case TargetKind::Body:
                ok = dt != DataType::Angle;
                break;
            case TargetKind::Joint:
                ok = (isPosition(dt) && anchored) ||
                     (dt == DataType::Angle && joint->type == JointType::Hinge);
                break;
            case TargetKind::Geom:
                ok = isPosition(dt) || isOrientation(dt);
                break;
            case TargetKind::Reporter:
                ok = positionReporter && (isPosition(dt) || isOrientation(dt) || isLinearVelocity(dt));
                break;
            case TargetKind::None:
                break;
            }
            break;
        case DataTargetType::Vector:
            ok = d.targetKind == TargetKind::Body || d.targetKind == TargetKind::Geom ||
                 (d.targetKind == TargetKind::Joint && anchored) ||
                 (d.targetKind == TargetKind::Reporter && positionReporter);
            break;
        case DataTargetType::Quaternion:
            ok = d.targetKind == TargetKind::Body || d.targetKind == TargetKind::Geom ||
                 (d.targetKind == TargetKind::Reporter && positionReporter);
            break;
        }
        if (!ok) {
            r.error(targetAttribute, "\"" + d.targetID +
                                         "\" cannot supply this data target's quantity (see "
                                         "the DATATARGET section of docs/outputs.md)");
            return;
        }
    }

    // Times and values: TargetTimes with TargetValues, or the older DurationValuePairs.
    const size_t width = d.type == DataTargetType::Scalar ? 1
                         : d.type == DataTargetType::Vector ? 3
                                                            : 4;
    const bool angleValues = d.type == DataTargetType::Scalar && d.dataType == DataType::Angle;
    auto valuesFrom = [&](const std::string &attribute, const std::vector<std::string> &tokens,
                          size_t first, size_t stride, size_t count) {
        for (size_t k = 0; k < count; ++k) {
            if (d.type == DataTargetType::Quaternion) {
                std::vector<std::string> q(tokens.begin() + long(first + k * stride),
                                           tokens.begin() + long(first + k * stride + 4));
                std::string problem;
                auto quaternion = parseQuaternionTokens(q, problem);
                if (!quaternion) {
                    r.error(attribute, "target " + std::to_string(k + 1) + ": " + problem);
                    return false;
                }
                d.values.insert(d.values.end(), {quaternion->w(), quaternion->x(),
                                                 quaternion->y(), quaternion->z()});
                continue;
            }
            for (size_t c = 0; c < width; ++c) {
                const std::string &token = tokens[first + k * stride + c];
                auto v = angleValues ? parseAngleToken(token) : parseNumber(token);
                if (!v) {
                    r.error(attribute, "expected a finite number" +
                                           std::string(angleValues ? " or angle" : "") +
                                           ", found \"" + token + "\"");
                    return false;
                }
                d.values.push_back(*v);
            }
        }
        return true;
    };
    if (r.has("TargetTimes") || r.has("TargetValues")) {
        auto times = r.numberList("TargetTimes", 1, Need::Required);
        auto valuesText = r.text("TargetValues", Need::Required);
        if (!times || !valuesText)
            return;
        d.times = *times;
        const auto tokens = tokenize(*valuesText);
        if (tokens.size() != d.times.size() * width) {
            r.error("TargetValues", "expected " + std::to_string(d.times.size() * width) +
                                        " values (" + std::to_string(width) + " for each of the " +
                                        std::to_string(d.times.size()) + " TargetTimes), found " +
                                        std::to_string(tokens.size()));
            return;
        }
        if (!valuesFrom("TargetValues", tokens, 0, width, d.times.size()))
            return;
        if (r.has("DurationValuePairs"))
            r.warning("DurationValuePairs", "ignored: TargetTimes and TargetValues are given");
    } else {
        if (d.type != DataTargetType::Scalar) {
            r.error("TargetTimes", "Vector and Quaternion data targets need TargetTimes and "
                                   "TargetValues");
            return;
        }
        auto text = r.text("DurationValuePairs", Need::Required);
        if (!text)
            return;
        const auto tokens = tokenize(*text);
        if (tokens.empty() || tokens.size() % 2) {
            r.error("DurationValuePairs", "expected pairs of numbers (time value ...), found " +
                                              std::to_string(tokens.size()) + " numbers");
            return;
        }
        for (size_t k = 0; k < tokens.size(); k += 2) {
            auto t = parseNumber(tokens[k]);
            if (!t) {
                r.error("DurationValuePairs", "expected a finite time, found \"" + tokens[k] + "\"");
                return;
            }
            d.times.push_back(*t);
        }
        if (!valuesFrom("DurationValuePairs", tokens, 1, 2, d.times.size()))
            return;
    }
    for (size_t k = 1; k < d.times.size(); ++k)
        if (d.times[k] <= d.times[k - 1]) {
            r.error(r.has("TargetTimes") ? "TargetTimes" : "DurationValuePairs",
                    "target times must increase: " + formatNumber(d.times[k]) + " follows " +
                        formatNumber(d.times[k - 1]));
            return;
        }
    ctx.model.dataTargets.push_back(std::move(d));
}

} // namespace gaitsym
