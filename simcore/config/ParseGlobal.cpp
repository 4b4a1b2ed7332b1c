// SPDX-License-Identifier: GPL-3.0-or-later
// Parsers for the model-wide elements: GLOBAL, IOCONTROL and ENVIRONMENT.
#include "ParseContext.h"
#include "Plausibility.h"
#include "StringGrammar.h"

#include <algorithm>

#include <cmath>

namespace gaitsym {

void parseGlobal(ParseContext &ctx, ElementReader &r)
{
    GlobalDescription &g = ctx.model.global;
    g.location = r.location();
    ctx.model.hasGlobal = true;

    if (auto h = r.number("IntegrationStepSize", Need::Required)) {
        if (*h <= 0)
            r.error("IntegrationStepSize",
                    "expected a step size greater than zero (typically 1e-4 s), found " +
                        formatNumber(*h));
        else
            g.integrationStepSize = *h;
    }
    ctx.integrationStepSize = g.integrationStepSize;
    ctx.conversionStepSize = g.integrationStepSize;
    if (auto v = r.text("Corrections", Need::Optional)) {
        std::string error;
        if (auto set = parseCorrections(*v, error))
            ctx.model.corrections = *set;
        else
            r.error("Corrections", error);
    }
    if (ctx.options.corrections)
        ctx.model.corrections = *ctx.options.corrections;
    if (auto v = r.vector3("GravityVector", Need::Required))
        g.gravity = *v;

    // World ERP/CFM: ERP+CFM, SpringConstant+DampingConstant, or SpringConstant+ERP.
    const bool springForm = r.has("SpringConstant");
    auto erpCfm = ctx.erpCfm(r, "ERP", "CFM", "SpringConstant", "DampingConstant");
    if (!springForm) {
        if (!r.has("ERP"))
            r.error("ERP", "required attribute ERP is missing (or give SpringConstant with "
                           "DampingConstant or ERP)");
        if (!r.has("CFM"))
            r.error("CFM", "required attribute CFM is missing (or give SpringConstant with "
                           "DampingConstant or ERP)");
    }
    if (erpCfm.erp)
        g.erp = *erpCfm.erp;
    if (erpCfm.cfm)
        g.cfm = *erpCfm.cfm;
    if (g.erp < 0 || g.erp > 1)
        r.error(springForm ? "SpringConstant" : "ERP",
                "the error reduction parameter must lie between 0 and 1, found " +
                    formatNumber(g.erp));
    if (g.cfm < 0)
        r.error(springForm ? "SpringConstant" : "CFM",
                "the constraint force mixing must not be negative, found " + formatNumber(g.cfm));

    if (auto s = r.text("StepType", Need::Optional)) {
        if (iequals(trim(*s), "WorldStep"))
            g.stepType = StepType::WorldStep;
        else if (iequals(trim(*s), "QuickStep"))
            g.stepType = StepType::QuickStep;
        else
            r.error("StepType", "unknown step type \"" + *s + "\": expected WorldStep or QuickStep");
    }
    if (auto v = r.number("ContactMaxCorrectingVel", Need::Required, true)) {
        if (*v < 0)
            r.error("ContactMaxCorrectingVel", "expected a speed of zero or more");
        else
            g.contactMaxCorrectingVel = *v;
    }
    if (auto v = r.number("ContactSurfaceLayer", Need::Required)) {
        if (*v < 0)
            r.error("ContactSurfaceLayer", "expected a depth of zero or more");
        else
            g.contactSurfaceLayer = *v;
    }
    if (auto v = r.boolean("AllowInternalCollisions", Need::Required))
        g.allowInternalCollisions = *v;
    if (auto v = r.boolean("AllowConnectedCollisions", Need::Optional))
        g.allowConnectedCollisions = *v;
    if (auto v = r.number("BMR", Need::Optional))
        g.bmr = *v;
    if (auto v = r.number("TimeLimit", Need::Required)) {
        if (*v < 0)
            r.error("TimeLimit", "expected a time of zero (no limit) or more");
        else
            g.timeLimit = *v;
    }
    if (auto v = r.number("MechanicalEnergyLimit", Need::Optional))
        g.mechanicalEnergyLimit = *v;
    if (auto v = r.number("MetabolicEnergyLimit", Need::Optional))
        g.metabolicEnergyLimit = *v;
    if (auto v = r.text("FitnessType", Need::Required)) {
        const std::string f = trim(*v);
        if (iequals(f, "DistanceTravelled"))
            g.fitnessType = FitnessType::DistanceTravelled;
        else if (iequals(f, "KinematicMatch"))
            g.fitnessType = FitnessType::KinematicMatch;
        else if (iequals(f, "KinematicMatchMiniMax"))
            g.fitnessType = FitnessType::KinematicMatchMiniMax;
        else if (iequals(f, "ClosestWarehouse"))
            r.error("FitnessType", "ClosestWarehouse was a stub in GaitSym 2014 and is not "
                                   "supported: expected DistanceTravelled, KinematicMatch or "
                                   "KinematicMatchMiniMax");
        else
            r.error("FitnessType", "unknown fitness type \"" + f +
                                       "\": expected DistanceTravelled, KinematicMatch or "
                                       "KinematicMatchMiniMax");
    }
    if (auto v = r.text("DistanceTravelledBodyID", Need::Required))
        g.distanceTravelledBodyID = trim(*v);

    if (auto v = r.text("OutputModelStateFilename", Need::Optional)) {
        g.outputModelStateFilename = trim(*v);
        g.hasOutputModelStateFilename = true;
        g.outputModelStateFilenameLocation = r.where("OutputModelStateFilename");
    }
    if (auto v = r.number("OutputModelStateAtTime", Need::Optional)) {
        g.outputModelStateAtTime = *v;
        g.hasOutputModelStateAtTime = true;
    }
    if (auto v = r.number("OutputModelStateAtCycle", Need::Optional)) {
        g.outputModelStateAtCycle = *v;
        g.hasOutputModelStateAtCycle = true;
    }
    if (auto v = r.boolean("MungeModelState", Need::Optional)) {
        g.mungeModelState = *v;
        g.hasMungeModelState = true;
    }
    if (auto v = r.boolean("AbortAfterModelStateOutput", Need::Optional))
        g.abortAfterModelStateOutput = *v;
    if (auto v = r.boolean("YUp", Need::Optional))
        g.yUp = *v;
    if (auto v = r.text("OutputKinematicsFile", Need::Optional)) {
        g.outputKinematicsFile = trim(*v);
        g.outputKinematicsFileLocation = r.where("OutputKinematicsFile");
    }
    if (auto v = r.text("InputKinematicsFile", Need::Optional))
        g.inputKinematicsFile = trim(*v);
    // Warehouse stubs of GaitSym 2014: accepted, no effect.
    for (const char *stub : {"WarehouseFailDistanceAbort", "WarehouseUnitIncreaseDistanceThreshold",
                             "WarehouseDecreaseThresholdFactor", "CurrentWarehouse"})
        if (r.has(stub))
            r.warning(stub, "warehouse features were stubs in GaitSym 2014; ignored");
}

void parseIoControl(ParseContext &ctx, ElementReader &r)
{
    if (auto v = r.boolean("OldStyleInputs", Need::Optional))
        ctx.oldStyleInputs = *v;
    if (auto text = r.text("IgnoreWarnings", Need::Optional)) {
        std::string unknown;
        for (const std::string &name : checkNameList(*text, unknown))
            if (std::find(ctx.model.ignoredWarnings.begin(), ctx.model.ignoredWarnings.end(),
                          name) == ctx.model.ignoredWarnings.end())
                ctx.model.ignoredWarnings.push_back(name);
        if (!unknown.empty())
            r.warning("IgnoreWarnings", "unknown warning name \"" + unknown +
                                            "\": expected some of " + checkNamesText());
    }
    if (auto left = r.text("SanityCheckLeft", Need::Optional)) {
        ctx.model.sanityCheckLeft = trim(*left);
        ctx.model.sanityCheckLocation = r.location();
        if (auto right = r.text("SanityCheckRight", Need::Required))
            ctx.model.sanityCheckRight = trim(*right);
        if (auto axis = r.text("SanityCheckAxis", Need::Required)) {
            const std::string a = trim(*axis);
            if (iequals(a, "x") || iequals(a, "y") || iequals(a, "z"))
                ctx.model.sanityCheckAxis = a;
            else
                r.error("SanityCheckAxis", "expected x, y or z, found \"" + a + "\"");
        }
        if (auto t = r.number("SanityCheckTolerance", Need::Optional)) {
            if (*t < 0)
                r.error("SanityCheckTolerance",
                        "expected a tolerance of zero or more, found " + formatNumber(*t));
            else
                ctx.model.sanityCheckTolerance = *t;
        }
    } else {
        r.accept("SanityCheckRight");
        r.accept("SanityCheckAxis");
        r.accept("SanityCheckTolerance");
    }
}

void parseEnvironment(ParseContext &ctx, ElementReader &r)
{
    auto v = r.numbers("Plane", 4, Need::Optional);
    if (!v)
        return;
    Eigen::Vector3d normal((*v)[0], (*v)[1], (*v)[2]);
    const double length = normal.norm();
    if (std::abs(length - 1.0) > 1e-3 || length == 0.0) {
        r.error("Plane", "the plane normal (a b c) must have length 1, found length " +
                             formatNumber(length));
        return;
    }
    if (std::abs(length - 1.0) > 1e-6)
        r.warning("Plane", "the plane normal has length " + formatNumber(length) +
                               ", not 1; it has been normalised");
    PlaneDescription plane;
    plane.location = r.where("Plane");
    plane.plane << normal / length, (*v)[3] / length;
    ctx.model.planes.push_back(plane);
}

} // namespace gaitsym
