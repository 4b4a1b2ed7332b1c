// SPDX-License-Identifier: GPL-3.0-or-later
// Parser for GEOM: Sphere, CappedCylinder and Box contact shapes and their contact parameters.
#include "ParseContext.h"
#include "StringGrammar.h"

namespace gaitsym {

void parseGeom(ParseContext &ctx, ElementReader &r, size_t elementIndex)
{
    if (!ctx.registerId(r, "GEOM"))
        return;
    GeomDescription g;
    g.id = r.id();
    g.location = r.location();
    g.elementIndex = elementIndex;

    auto type = r.text("Type", Need::Required);
    if (!type)
        return;
    const std::string t = trim(*type);
    if (t == "Sphere")
        g.type = GeomType::Sphere;
    else if (t == "CappedCylinder")
        g.type = GeomType::CappedCylinder;
    else if (t == "Box")
        g.type = GeomType::Box;
    else {
        r.error("Type", "unknown geom type \"" + t + "\": expected Sphere, CappedCylinder or Box");
        r.acceptAll();
        return;
    }

    Frame body;
    auto bodyName = r.text("BodyID", Need::Required);
    if (!bodyName || !ctx.lookupBody(r, "BodyID", trim(*bodyName), false, body, &g.bodyID))
        return;

    // Old-style inputs give the offset in the body frame; new style in the world.
    const Frame bare = ctx.oldStyleInputs ? body : Frame();
    auto position = ctx.point(r, "Position", Need::Required, bare);
    auto orientation = ctx.orientation(r, "Quaternion", Need::Required, bare);
    if (!position || !orientation)
        return;
    g.offset = body.pointToLocal(*position);
    g.offsetOrientation = (body.orientation.conjugate() * *orientation).normalized();

    switch (g.type) {
    case GeomType::Sphere:
        if (auto v = r.positiveNumber("Radius", Need::Required))
            g.radius = *v;
        else
            return;
        break;
    case GeomType::CappedCylinder: {
        auto radius = r.positiveNumber("Radius", Need::Required);
        auto length = r.number("Length", Need::Required);
        if (!radius || !length)
            return;
        if (*length < 0) {
            r.error("Length", "expected a length of zero or more, found " + formatNumber(*length));
            return;
        }
        g.radius = *radius;
        g.length = *length;
        break;
    }
    case GeomType::Box: {
        auto d = r.vector3("Dimensions", Need::Required);
        if (!d)
            return;
        if (d->minCoeff() <= 0) {
            r.error("Dimensions", "every box dimension must be greater than zero");
            return;
        }
        g.dimensions = *d;
        break;
    }
    }

    auto erpCfm = ctx.erpCfm(r, "ContactSoftERP", "ContactSoftCFM", "SpringConstant",
                             "DampingConstant");
    if (erpCfm.erp)
        g.softERP = *erpCfm.erp;
    if (erpCfm.cfm)
        g.softCFM = *erpCfm.cfm;
    if (auto v = r.number("Bounce", Need::Optional))
        g.bounce = *v;
    if (auto v = r.number("Mu", Need::Optional, true)) {
        if (*v < 0)
            r.error("Mu", "expected a friction coefficient of zero or more (or infinity)");
        else
            g.mu = *v;
    }
    if (auto v = r.boolean("Abort", Need::Optional))
        g.abort = *v;
    ctx.model.geoms.push_back(std::move(g));
}

} // namespace gaitsym
