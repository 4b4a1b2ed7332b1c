// SPDX-License-Identifier: GPL-3.0-or-later
// Parser for JOINT: Hinge, FloatingHinge, Ball, Fixed, Universal, AMotor and Slider.
#include "ParseContext.h"
#include "StringGrammar.h"

namespace gaitsym {

namespace {

// Stop CFM/ERP (or their spring forms) and StopBounce, shared by Hinge and Slider.
void parseStopParameters(ParseContext &ctx, ElementReader &r, JointDescription &j)
{
    auto erpCfm = ctx.erpCfm(r, "StopERP", "StopCFM", "StopSpringConstant", "StopDampingConstant");
    j.stop.erp = erpCfm.erp;
    j.stop.cfm = erpCfm.cfm;
    if (auto t = r.text("StopBounce", Need::Optional)) {
        if (auto b = parseBoolean(*t))
            j.stop.bounce = *b ? 1.0 : 0.0;
        else if (auto x = parseNumber(trim(*t)); x && *x >= 0 && *x <= 1)
            j.stop.bounce = *x;
        else
            r.error("StopBounce", "expected true, false or a restitution between 0 and 1, found \"" +
                                      *t + "\"");
    }
}

// ParamLoStop/ParamHiStop, as angles or as distances (Slider, AMotor use the same names).
void parseStops(ElementReader &r, JointDescription &j, bool angles)
{
    auto lo = angles ? r.angle("ParamLoStop", Need::Optional)
                     : r.number("ParamLoStop", Need::Optional);
    auto hi = angles ? r.angle("ParamHiStop", Need::Optional)
                     : r.number("ParamHiStop", Need::Optional);
    if (lo)
        j.loStop = *lo;
    if (hi)
        j.hiStop = *hi;
    j.hasStops = lo || hi;
    if (lo && hi && *lo >= *hi)
        r.error("ParamLoStop", "the low stop (" + formatNumber(*lo) +
                                   ") must be below the high stop (" + formatNumber(*hi) + ")");
}

void parseTorqueLimits(ElementReader &r, JointDescription &j)
{
    if (auto v = r.number("LoStopTorqueLimit", Need::Optional))
        j.loStopTorqueLimit = *v;
    if (auto v = r.number("HiStopTorqueLimit", Need::Optional))
        j.hiStopTorqueLimit = *v;
    if (j.loStopTorqueLimit >= j.hiStopTorqueLimit)
        r.error("LoStopTorqueLimit", "the low torque limit must be below the high torque limit");
    if (auto v = r.integer("StopTorqueWindow", Need::Optional)) {
        if (*v < 0)
            r.error("StopTorqueWindow", "expected a number of steps of zero or more");
        else
            j.stopTorqueWindow = *v;
    }
}

} // namespace

void parseJoint(ParseContext &ctx, ElementReader &r, size_t elementIndex)
{
    if (!ctx.registerId(r, "JOINT"))
        return;
    JointDescription j;
    j.id = r.id();
    j.location = r.location();
    j.elementIndex = elementIndex;

    auto type = r.text("Type", Need::Required);
    if (!type)
        return;
    j.typeName = trim(*type);
    static const std::pair<const char *, JointType> types[] = {
        {"Hinge", JointType::Hinge},         {"FloatingHinge", JointType::FloatingHinge},
        {"Ball", JointType::Ball},           {"Fixed", JointType::Fixed},
        {"Universal", JointType::Universal}, {"AMotor", JointType::AMotor},
        {"Slider", JointType::Slider}};
    bool known = false;
    for (const auto &[name, value] : types)
        if (j.typeName == name) {
            j.type = value;
            known = true;
        }
    if (!known) {
        r.error("Type", "unknown joint type \"" + j.typeName +
                            "\": expected Hinge, FloatingHinge, Ball, Fixed, Universal, AMotor or "
                            "Slider");
        r.acceptAll();
        return;
    }

    Frame frame1, frame2;
    auto b1 = r.text("Body1ID", Need::Required);
    auto b2 = r.text("Body2ID", Need::Required);
    if (!b1 || !b2)
        return;
    if (!ctx.lookupBody(r, "Body1ID", trim(*b1), true, frame1, &j.body1ID) ||
        !ctx.lookupBody(r, "Body2ID", trim(*b2), true, frame2, &j.body2ID))
        return;
    if (j.body1ID.empty() && j.body2ID.empty()) {
        r.error("Body2ID", "both bodies are World: a joint needs at least one BODY");
        return;
    }
    if (j.body1ID == j.body2ID) {
        r.error("Body2ID", "Body1ID and Body2ID are the same body: a joint connects two bodies");
        return;
    }

    // Old-style inputs give joint anchors and axes in Body1's frame; new style in the world.
    const Frame bare = ctx.oldStyleInputs ? frame1 : Frame();

    switch (j.type) {
    case JointType::Hinge: {
        auto anchor = ctx.point(r, "HingeAnchor", Need::Required, bare);
        auto axis = ctx.direction(r, "HingeAxis", Need::Required, bare);
        if (!anchor || !axis)
            return;
        j.anchor = *anchor;
        j.axis = *axis;
        if (auto v = r.angle("StartAngleReference", Need::Optional))
            j.startReference = *v;
        parseStops(r, j, true);
        parseTorqueLimits(r, j);
        parseStopParameters(ctx, r, j);
        if (r.has("Body2HingeAnchor"))
            j.anchor2 = ctx.point(r, "Body2HingeAnchor", Need::Optional, frame2);
        r.accept("Body2HingeAxis");
        break;
    }
    case JointType::FloatingHinge: {
        auto axis = ctx.direction(r, "FloatingHingeAxis", Need::Required, bare);
        if (!axis)
            return;
        j.axis = *axis;
        if (auto v = r.angle("StartAngleReference", Need::Optional))
            j.startReference = *v;
        parseStops(r, j, true);
        break;
    }
    case JointType::Ball: {
        auto anchor = ctx.point(r, "BallAnchor", Need::Required, bare);
        if (!anchor)
            return;
        j.anchor = *anchor;
        if (r.has("Body2BallAnchor"))
            j.anchor2 = ctx.point(r, "Body2BallAnchor", Need::Optional, frame2);
        r.accept("EulerReferenceVectors");
        if (auto mode = r.text("AxisMode", Need::Optional)) {
            const std::string m = trim(*mode);
            if (m == "FixedEuler")
                j.axisMode = BallAxisMode::FixedEuler;
            else if (m == "UserEuler")
                j.axisMode = BallAxisMode::UserEuler;
            else {
                r.error("AxisMode", "unknown axis mode \"" + m +
                                        "\": expected FixedEuler or UserEuler");
                return;
            }
            // FixedEuler: Axis0 in Body1's frame, Axis2 in Body2's; UserEuler: all in Body1's.
            const bool user = j.axisMode == BallAxisMode::UserEuler;
            for (int i = 0; i < 3; ++i) {
                if (i == 1 && !user) {
                    r.accept("Axis1");
                    continue;
                }
                const std::string name = "Axis" + std::to_string(i);
                auto v = r.vector3(name, Need::Required);
                if (!v)
                    return;
                if (v->norm() < 1e-12) {
                    r.error(name, "the axis has zero length: expected a direction");
                    return;
                }
                const Frame &f = (i == 2 && !user) ? frame2 : frame1;
                j.ballAxes[i] = (f.orientation * *v).normalized();
            }
            if (!user)
                j.ballAxes[1] = j.ballAxes[2].cross(j.ballAxes[0]).normalized();
            for (int i = 0; i < 3; ++i) {
                const std::string lo = "ParamLoStop" + std::to_string(i);
                const std::string hi = "ParamHiStop" + std::to_string(i);
                if (auto v = r.angle(lo, Need::Optional))
                    j.ballLo[i] = *v;
                if (auto v = r.angle(hi, Need::Optional))
                    j.ballHi[i] = *v;
                if (j.ballLo[i] >= j.ballHi[i])
                    r.error(lo, "the low stop must be below the high stop");
            }
            if (user)
                ctx.compatibilityWarning(r, "AxisMode",
                                         "UserEuler uses all three axes as given",
                                         "Ball joints with UserEuler axes");
        }
        break;
    }
    case JointType::Fixed:
        break;
    case JointType::Universal: {
        auto anchor = ctx.point(r, "UniversalAnchor", Need::Required, bare);
        auto axis1 = ctx.direction(r, "UniversalAxis1", Need::Required, bare);
        auto axis2 = ctx.direction(r, "UniversalAxis2", Need::Required, bare);
        if (!anchor || !axis1 || !axis2)
            return;
        j.anchor = *anchor;
        j.axis = *axis1;
        j.axis2 = *axis2;
        if (std::abs(j.axis.dot(j.axis2)) > 1e-6) {
            r.error("UniversalAxis2", "the two universal axes must be perpendicular (their dot "
                                      "product is " +
                                          formatNumber(j.axis.dot(j.axis2)) + ")");
            return;
        }
        ctx.compatibilityWarning(r, "UniversalAxis2",
                                 "the second universal axis is honoured (GaitSym 2014 ignored it)",
                                 "Universal joints");
        break;
    }
    case JointType::AMotor: {
        // The AMotor axis always uses the string grammar (bare numbers are world).
        auto axis = ctx.direction(r, "Axis", Need::Required, Frame());
        if (!axis)
            return;
        j.axis = *axis;
        parseStops(r, j, true);
        if (j.hasStops && ((r.has("ParamLoStop") && j.loStop < -M_PI) ||
                           (r.has("ParamHiStop") && j.hiStop > M_PI)))
            r.error(r.has("ParamLoStop") && j.loStop < -M_PI ? "ParamLoStop" : "ParamHiStop",
                    "AMotor stops must lie between -pi and pi");
        if (auto v = r.number("MaxTorque", Need::Optional)) {
            if (*v < 0)
                r.error("MaxTorque", "expected a torque of zero or more");
            else
                j.maxTorque = *v;
            if (auto tv = r.number("TargetVelocity", Need::Required))
                j.targetVelocity = *tv;
        } else if (r.has("TargetVelocity")) {
            r.warning("TargetVelocity", "has no effect without MaxTorque");
        }
        break;
    }
    case JointType::Slider: {
        auto axis = ctx.direction(r, "SliderAxis", Need::Required, bare);
        if (!axis)
            return;
        j.axis = *axis;
        if (auto v = r.number("StartDistanceReference", Need::Optional))
            j.startReference = *v;
        parseStops(r, j, false);
        parseStopParameters(ctx, r, j);
        break;
    }
    }
    ctx.model.joints.push_back(std::move(j));
}

} // namespace gaitsym
