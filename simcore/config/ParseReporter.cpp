// SPDX-License-Identifier: GPL-3.0-or-later
// Parser for REPORTER: Position, Torque and SwingClearanceAbort reporters.
#include "ParseContext.h"
#include "StringGrammar.h"

namespace gaitsym {

void parseReporter(ParseContext &ctx, ElementReader &r, size_t elementIndex)
{
    if (!ctx.registerId(r, "REPORTER"))
        return;
    ReporterDescription rep;
    rep.id = r.id();
    rep.location = r.location();
    rep.elementIndex = elementIndex;
    auto type = r.text("Type", Need::Required);
    if (!type)
        return;
    const std::string t = trim(*type);
    if (t == "Position")
        rep.type = ReporterType::Position;
    else if (t == "Torque")
        rep.type = ReporterType::Torque;
    else if (t == "SwingClearanceAbort")
        rep.type = ReporterType::SwingClearanceAbort;
    else {
        r.error("Type", "unknown reporter type \"" + t +
                            "\": expected Position, Torque or SwingClearanceAbort");
        return;
    }
    Frame body;
    auto bodyName = r.text("BodyID", Need::Required);
    if (!bodyName || !ctx.lookupBody(r, "BodyID", trim(*bodyName), false, body, &rep.bodyID))
        return;

    if (rep.type == ReporterType::Torque) {
        auto pivot = ctx.point(r, "PivotPoint", Need::Required, Frame());
        if (!pivot)
            return;
        rep.offset = body.pointToLocal(*pivot);
        if (r.has("Axis")) {
            auto axis = ctx.direction(r, "Axis", Need::Optional, Frame());
            if (!axis)
                return;
            rep.axis = body.orientation.conjugate() * *axis;
        }
        auto muscle = r.text("MuscleID", Need::Required);
        if (!muscle)
            return;
        rep.muscleID = trim(*muscle);
        const MuscleDescription *m = nullptr;
        for (const auto &x : ctx.model.muscles)
            if (x.id == rep.muscleID)
                m = &x;
        if (!m) {
            r.error("MuscleID", "no earlier MUSCLE has the ID \"" + rep.muscleID + "\"");
            return;
        }
        // The torque is the one the muscle applies to this body, so it must attach to it.
        const StrapDescription &s = m->strap;
        bool attaches = s.origin.bodyID == rep.bodyID || s.insertion.bodyID == rep.bodyID ||
                        ((s.type == StrapType::CylinderWrap || s.type == StrapType::TwoCylinderWrap) &&
                         s.cylinderBodyID == rep.bodyID);
        for (const auto &v : s.viaPoints)
            attaches = attaches || v.bodyID == rep.bodyID;
        if (!attaches) {
            r.error("MuscleID", "MUSCLE \"" + rep.muscleID + "\" does not attach to BODY \"" +
                                    rep.bodyID +
                                    "\": a Torque reporter measures a muscle on a body it "
                                    "pulls (use the proximal or the distal body)");
            return;
        }
        ctx.model.reporters.push_back(std::move(rep));
        return;
    }

    if (r.has("Position")) {
        auto p = ctx.point(r, "Position", Need::Optional, Frame());
        if (!p)
            return;
        rep.offset = body.pointToLocal(*p);
    } else if (rep.type == ReporterType::SwingClearanceAbort) {
        r.error("Position", "required attribute Position is missing");
        return;
    }
    if (r.has("Quaternion")) {
        auto q = ctx.orientation(r, "Quaternion", Need::Optional, Frame());
        if (!q)
            return;
        rep.offsetOrientation = (body.orientation.conjugate() * *q).normalized();
    }
    if (rep.type == ReporterType::SwingClearanceAbort) {
        auto height = r.number("HeightThreshold", Need::Required);
        auto velocity = r.number("VelocityThreshold", Need::Required);
        if (!height || !velocity)
            return;
        rep.heightThreshold = *height;
        rep.velocityThreshold = *velocity;
        if (auto up = r.text("UpAxis", Need::Optional)) {
            const std::string u = trim(*up);
            if (iequals(u, "x"))
                rep.upAxis = 0;
            else if (iequals(u, "y"))
                rep.upAxis = 1;
            else if (iequals(u, "z"))
                rep.upAxis = 2;
            else {
                r.error("UpAxis", "expected X, Y or Z, found \"" + u + "\"");
                return;
            }
        }
        if (r.has("DirectionAxis")) {
            auto d = ctx.direction(r, "DirectionAxis", Need::Optional, Frame());
            if (!d)
                return;
            rep.directionAxis = *d;
        }
    }
    ctx.model.reporters.push_back(std::move(rep));
}

} // namespace gaitsym
