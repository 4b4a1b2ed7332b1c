// SPDX-License-Identifier: GPL-3.0-or-later
// Parser for MUSCLE: the strap (the muscle's path) and the contraction model's parameters.
#include "ParseContext.h"
#include "StringGrammar.h"

namespace gaitsym {

namespace {

// "<Name>BodyID" and "<Name>" as a point on that body (old style: numbers in the body's frame).
bool parseAttachment(ParseContext &ctx, ElementReader &r, const std::string &pointName,
                     const std::vector<std::string> &bodyNames, AttachmentDescription &out)
{
    std::string bodyAttribute = bodyNames.front();
    std::optional<std::string> body;
    for (const auto &name : bodyNames) {
        if (r.has(name)) {
            bodyAttribute = name;
            body = r.text(name, Need::Required);
            break;
        }
    }
    if (!body) {
        r.error(bodyAttribute, "required attribute " + bodyAttribute + " is missing");
        return false;
    }
    Frame frame;
    if (!ctx.lookupBody(r, bodyAttribute, trim(*body), true, frame, &out.bodyID))
        return false;
    auto p = ctx.point(r, pointName, Need::Required, ctx.oldStyleInputs ? frame : Frame());
    if (!p)
        return false;
    out.world = *p;
    out.local = frame.pointToLocal(*p);
    return true;
}

std::optional<StrainModel> strainModel(ElementReader &r, const std::string &attribute, Need need,
                                       bool caseSensitive)
{
    auto t = r.text(attribute, need);
    if (!t)
        return std::nullopt;
    const std::string v = trim(*t);
    if (caseSensitive ? v == "Linear" : iequals(v, "Linear"))
        return StrainModel::Linear;
    if (caseSensitive ? v == "Square" : iequals(v, "Square"))
        return StrainModel::Square;
    r.error(attribute, "unknown strain model \"" + v + "\": expected Linear or Square");
    return std::nullopt;
}

bool parseStrap(ParseContext &ctx, ElementReader &r, StrapDescription &s)
{
    auto type = r.text("Strap", Need::Required);
    if (!type)
        return false;
    const std::string t = trim(*type);
    static const std::pair<const char *, StrapType> types[] = {
        {"TwoPoint", StrapType::TwoPoint},
        {"ThreePoint", StrapType::ThreePoint},
        {"NPoint", StrapType::NPoint},
        {"CylinderWrap", StrapType::CylinderWrap},
        {"TwoCylinderWrap", StrapType::TwoCylinderWrap}};
    bool known = false;
    for (const auto &[name, value] : types)
        if (t == name) {
            s.type = value;
            known = true;
        }
    if (!known) {
        r.error("Strap", "unknown strap type \"" + t +
                             "\": expected TwoPoint, ThreePoint, NPoint, CylinderWrap or "
                             "TwoCylinderWrap");
        return false;
    }
    bool ok = parseAttachment(ctx, r, "Origin", {"OriginBodyID"}, s.origin);
    ok = parseAttachment(ctx, r, "Insertion", {"InsertionBodyID"}, s.insertion) && ok;

    if (s.type == StrapType::ThreePoint) {
        AttachmentDescription mid;
        ok = parseAttachment(ctx, r, "MidPoint", {"MidPointBodyID"}, mid) && ok;
        s.viaPoints.push_back(mid);
    } else if (s.type == StrapType::NPoint) {
        for (int i = 0;; ++i) {
            const std::string name = "ViaPoint" + std::to_string(i);
            if (!r.has(name))
                break;
            AttachmentDescription via;
            ok = parseAttachment(ctx, r, name,
                                 {"ViaPointBody" + std::to_string(i), name + "BodyID"}, via) &&
                 ok;
            s.viaPoints.push_back(via);
        }
        if (s.viaPoints.empty()) {
            r.error("ViaPoint0", "an NPoint strap needs at least one via point (ViaPoint0 with "
                                 "ViaPoint0BodyID)");
            ok = false;
        }
    } else if (s.type == StrapType::CylinderWrap || s.type == StrapType::TwoCylinderWrap) {
        Frame body;
        auto bodyName = r.text("CylinderBodyID", Need::Required);
        if (!bodyName ||
            !ctx.lookupBody(r, "CylinderBodyID", trim(*bodyName), true, body, &s.cylinderBodyID))
            return false;
        const Frame bare = ctx.oldStyleInputs ? body : Frame();
        auto position = [&](const std::string &name, Eigen::Vector3d &out) {
            auto p = ctx.point(r, name, Need::Required, bare);
            if (p)
                out = body.pointToLocal(*p);
            return bool(p);
        };
        auto radius = [&](const std::string &name, double &out) {
            auto v = r.number(name, Need::Required);
            if (v && *v == 0) {
                r.error(name, "the cylinder radius must not be zero (its sign picks the wrap "
                              "direction)");
                return false;
            }
            if (v)
                out = *v;
            return bool(v);
        };
        if (s.type == StrapType::CylinderWrap) {
            ok = position("CylinderPosition", s.cylinderPosition) && ok;
            ok = radius("CylinderRadius", s.cylinderRadius) && ok;
        } else {
            ok = position("Cylinder1Position", s.cylinderPosition) && ok;
            ok = radius("Cylinder1Radius", s.cylinderRadius) && ok;
            ok = position("Cylinder2Position", s.cylinder2Position) && ok;
            ok = radius("Cylinder2Radius", s.cylinder2Radius) && ok;
        }
        if (r.has("CylinderQuaternion")) {
            auto q = ctx.orientation(r, "CylinderQuaternion", Need::Required, bare);
            if (!q)
                return false;
            s.cylinderOrientation = (body.orientation.conjugate() * *q).normalized();
            if (r.has("CylinderAxis"))
                r.warning("CylinderAxis", "ignored: CylinderQuaternion is given");
        } else if (r.has("CylinderAxis")) {
            auto axis = ctx.direction(r, "CylinderAxis", Need::Required, bare);
            if (!axis)
                return false;
            const Eigen::Vector3d local = body.orientation.conjugate() * *axis;
            s.cylinderOrientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), local);
        } else {
            r.error("CylinderQuaternion", "a cylinder wrap needs CylinderQuaternion or CylinderAxis");
            return false;
        }
        // The origin and insertion must lie outside the cylinder(s) at the start.
        const Eigen::Quaterniond q = body.orientation * s.cylinderOrientation;
        const Eigen::Vector3d axis = q * Eigen::Vector3d::UnitZ();
        auto inside = [&](const Eigen::Vector3d &centreLocal, double r0,
                          const Eigen::Vector3d &p) {
            const Eigen::Vector3d d = p - body.pointToWorld(centreLocal);
            return (d - axis * d.dot(axis)).norm() < std::abs(r0);
        };
        for (const auto &[name, point] :
             {std::pair<const char *, const AttachmentDescription *>{"Origin", &s.origin},
              {"Insertion", &s.insertion}}) {
            if (!ok)
                break;
            if (inside(s.cylinderPosition, s.cylinderRadius, point->world) ||
                (s.type == StrapType::TwoCylinderWrap &&
                 inside(s.cylinder2Position, s.cylinder2Radius, point->world))) {
                r.error(name, std::string("the ") + name +
                                  " lies inside the wrap cylinder at the start: it must be "
                                  "outside");
                ok = false;
            }
        }
    }
    return ok;
}

} // namespace

void parseMuscle(ParseContext &ctx, ElementReader &r, size_t elementIndex)
{
    if (!ctx.registerId(r, "MUSCLE"))
        return;
    MuscleDescription m;
    m.id = r.id();
    m.location = r.location();
    m.elementIndex = elementIndex;

    auto type = r.text("Type", Need::Required);
    if (!type)
        return;
    m.typeName = trim(*type);
    static const std::pair<const char *, MuscleType> types[] = {
        {"MinettiAlexander", MuscleType::MinettiAlexander},
        {"MinettiAlexanderExtended", MuscleType::MinettiAlexanderExtended},
        {"MinettiAlexanderComplete", MuscleType::MinettiAlexanderComplete},
        {"UmbergerGerritsenMartin", MuscleType::UmbergerGerritsenMartin},
        {"DampedSpring", MuscleType::DampedSpring}};
    bool known = false;
    for (const auto &[name, value] : types)
        if (m.typeName == name) {
            m.type = value;
            known = true;
        }
    if (!known) {
        r.error("Type", "unknown muscle type \"" + m.typeName +
                            "\": expected MinettiAlexander, MinettiAlexanderExtended, "
                            "MinettiAlexanderComplete, UmbergerGerritsenMartin or DampedSpring");
        return;
    }
    if (!parseStrap(ctx, r, m.strap))
        return;

    bool ok = true;
    auto positive = [&](const char *name, double &out) {
        auto v = r.positiveNumber(name, Need::Required);
        if (v)
            out = *v;
        ok = ok && v;
    };
    auto anyNumber = [&](const char *name, double &out, Need need = Need::Required) {
        auto v = r.number(name, need);
        if (v)
            out = *v;
        ok = ok && (v || need == Need::Optional);
    };
    auto flag = [&](const char *name, bool &out, Need need = Need::Required) {
        auto v = r.boolean(name, need);
        if (v)
            out = *v;
        ok = ok && (v || need == Need::Optional);
    };
    auto strain = [&](const char *name, StrainModel &out, bool caseSensitive) {
        auto v = strainModel(r, name, Need::Required, caseSensitive);
        if (v)
            out = *v;
        ok = ok && v;
    };

    switch (m.type) {
    case MuscleType::MinettiAlexander:
    case MuscleType::MinettiAlexanderExtended:
    case MuscleType::MinettiAlexanderComplete:
        positive("PCA", m.pca);
        positive("FibreLength", m.fibreLength);
        positive("ForcePerUnitArea", m.forcePerUnitArea);
        positive("VMaxFactor", m.vMaxFactor);
        positive("ActivationK", m.activationK);
        if (m.type == MuscleType::MinettiAlexander)
            break;
        anyNumber("TendonLength", m.tendonLength);
        positive("SerialStrainAtFmax", m.serialStrainAtFmax);
        anyNumber("ParallelStrainAtFmax", m.parallelStrainAtFmax);
        anyNumber("InitialFibreLength", m.initialFibreLength, Need::Optional);
        if (m.type == MuscleType::MinettiAlexanderExtended) {
            flag("ActivationKinetics", m.activationKinetics);
            // Our additions, written by model-state files: the activation state (with
            // ActivationKinetics) and the tendon's stiffness when it was sized with 1 mm.
            if (auto v = r.number("StartActivation", Need::Optional))
                m.startActivation = *v;
            if (auto v = r.positiveNumber("SerialStiffness", Need::Optional))
                m.savedSerialStiffness = *v;
            break;
        }
        positive("Width", m.width);
        anyNumber("SerialStrainRateAtFmax", m.serialStrainRateAtFmax);
        anyNumber("ParallelStrainRateAtFmax", m.parallelStrainRateAtFmax);
        strain("SerialStrainModel", m.serialStrainModel, false);
        strain("ParallelStrainModel", m.parallelStrainModel, false);
        flag("ActivationKinetics", m.activationKinetics, Need::Optional);
        if (m.activationKinetics) {
            anyNumber("FastTwitchProportion", m.fastTwitchProportion);
            positive("TActivationA", m.tActivationA);
            anyNumber("TActivationB", m.tActivationB);
            positive("TDeactivationA", m.tDeactivationA);
            anyNumber("TDeactivationB", m.tDeactivationB);
        } else {
            for (const char *unused : {"FastTwitchProportion", "TActivationA", "TActivationB",
                                       "TDeactivationA", "TDeactivationB"})
                r.accept(unused);
        }
        if (auto v = r.positiveNumber("ActivationRate", Need::Optional))
            m.activationRate = *v;
        if (auto v = r.number("StartActivation", Need::Optional))
            m.startActivation = *v;
        break;
    case MuscleType::UmbergerGerritsenMartin:
        positive("PCA", m.pca);
        positive("FibreLength", m.fibreLength);
        anyNumber("TendonLength", m.tendonLength);
        strain("SerialStrainModel", m.serialStrainModel, true);
        positive("SerialStrainAtFmax", m.serialStrainAtFmax);
        strain("ParallelStrainModel", m.parallelStrainModel, true);
        anyNumber("ParallelStrainAtFmax", m.parallelStrainAtFmax);
        positive("ForcePerUnitArea", m.forcePerUnitArea);
        positive("VMaxFactor", m.vMaxFactor);
        positive("MuscleDensity", m.muscleDensity);
        anyNumber("FastTwitchProportion", m.fastTwitchProportion);
        positive("Width", m.width);
        flag("Aerobic", m.aerobic);
        flag("AllowReverseWork", m.allowReverseWork);
        // Our additions, written by model-state files: the fibre length and activation states.
        anyNumber("InitialFibreLength", m.initialFibreLength, Need::Optional);
        if (auto v = r.number("StartActivation", Need::Optional))
            m.startActivation = *v;
        if (m.fastTwitchProportion < 0 || m.fastTwitchProportion > 1) {
            r.error("FastTwitchProportion", "expected a proportion between 0 and 1");
            ok = false;
        }
        break;
    case MuscleType::DampedSpring:
        positive("UnloadedLength", m.unloadedLength);
        anyNumber("SpringConstant", m.springConstant);
        positive("Area", m.area);
        anyNumber("Damping", m.damping);
        if (m.springConstant < 0 || m.damping < 0) {
            r.error(m.springConstant < 0 ? "SpringConstant" : "Damping",
                    "expected a value of zero or more");
            ok = false;
        }
        break;
    }
    if (auto v = r.number("StrapLength", Need::Optional))
        m.savedStrapLength = *v;
    if (auto v = r.number("StrapVelocity", Need::Optional))
        m.savedStrapVelocity = *v;
    if (m.savedStrapLength.has_value() != m.savedStrapVelocity.has_value()) {
        r.error(m.savedStrapLength ? "StrapVelocity" : "StrapLength",
                "StrapLength and StrapVelocity (written by model-state files) go together");
        ok = false;
    }
    if (ok)
        ctx.model.muscles.push_back(std::move(m));
}

} // namespace gaitsym
