// SPDX-License-Identifier: GPL-3.0-or-later
// ModelParser: reads a GAITSYMODE file into a ModelDescription, element by element in document
// order (GLOBAL first, because its step size converts spring constants elsewhere).
#include "CorrectionNotes.h"
#include "ModelDescription.h"
#include "ParseContext.h"
#include "SanityCheck.h"
#include "StringGrammar.h"

namespace gaitsym {

namespace {

void parseDocument(ModelDescription &model, const ParseOptions &options)
{
    ParseContext ctx(model, options);
    const XmlDocument &doc = model.document;
    ctx.prescan(doc);

    // GLOBAL is read before everything else.
    const XmlElement *global = nullptr;
    for (const auto &e : doc.elements) {
        if (e.name != "GLOBAL")
            continue;
        if (global) {
            model.diagnostics.error(e.location, "GLOBAL", "", "",
                                    "a second GLOBAL element: a model has exactly one (the first "
                                    "is at line " +
                                        std::to_string(global->location.line) + ")");
            continue;
        }
        global = &e;
        ElementReader reader(e, model.diagnostics, options.limits, options.attributeObserver);
        parseGlobal(ctx, reader);
        reader.reportUnused();
    }
    if (!global) {
        const SourceLocation where = doc.rootLocation;
        model.diagnostics.error(where, "GAITSYMODE", "", "",
                                "the required GLOBAL element is missing");
    }

    // GaitSym 2014 read GLOBAL where it stands, so elements before it converted their spring
    // constants with a step size of 0 (behaviour notes 9); global-first uses GLOBAL's step.
    if (!model.corrections.has(Correction::GlobalFirst))
        ctx.conversionStepSize = 0;
    for (size_t i = 0; i < doc.elements.size(); ++i) {
        const XmlElement &e = doc.elements[i];
        ElementReader reader(e, model.diagnostics, options.limits, options.attributeObserver);
        const int errorsBefore = model.diagnostics.errorCount();
        if (e.name == "GLOBAL") {
            ctx.conversionStepSize = ctx.integrationStepSize;
            continue;
        } else if (e.name == "IOCONTROL") {
            parseIoControl(ctx, reader);
        } else if (e.name == "ENVIRONMENT") {
            parseEnvironment(ctx, reader);
        } else if (e.name == "BODY") {
            parseBody(ctx, reader, i);
        } else if (e.name == "MARKER") {
            parseMarker(ctx, reader);
        } else if (e.name == "JOINT") {
            parseJoint(ctx, reader, i);
        } else if (e.name == "GEOM") {
            parseGeom(ctx, reader, i);
        } else if (e.name == "REPORTER") {
            parseReporter(ctx, reader, i);
        } else if (e.name == "INTERFACE") {
            if (auto v = reader.text("TrackBodyID", Need::Optional))
                model.trackBodyID = trim(*v);
            reader.acceptAll(); // GaitSym 2014's colours and sizes: the viewers' preferences
        } else if (e.name == "STATE") {
            if (auto v = reader.number("SimulationTime", Need::Optional))
                model.stateSimulationTime = *v;
            reader.acceptAll();
        } else if (e.name == "MUSCLE") {
            parseMuscle(ctx, reader, i);
        } else if (e.name == "DRIVER") {
            parseDriver(ctx, reader, i);
        } else if (e.name == "CONTROLLER") {
            parseController(ctx, reader, i);
        } else if (e.name == "DATATARGET") {
            parseDataTarget(ctx, reader, i);
        } else if (e.name == "WAREHOUSE") {
            reader.warning("", "WAREHOUSE was a stub in GaitSym 2014; ignored");
            reader.acceptAll();
        } else {
            model.diagnostics.warning(e.location, e.name, reader.id(), "",
                                      "unknown element <" + e.name + ">; ignored");
            continue;
        }
        // An element that failed part way has attributes nobody read; they are not unknown.
        if (model.diagnostics.errorCount() == errorsBefore)
            reader.reportUnused();
    }

    if (global && !model.global.distanceTravelledBodyID.empty() &&
        !model.findBody(model.global.distanceTravelledBodyID)) {
        ElementReader reader(*global, model.diagnostics, options.limits);
        reader.error("DistanceTravelledBodyID", "no BODY has the ID \"" +
                                                    model.global.distanceTravelledBodyID +
                                                    "\": expected the ID of a BODY in the file");
    }
    if (!model.trackBodyID.empty() && !model.findBody(model.trackBodyID)) {
        for (const auto &e : doc.elements)
            if (e.name == "INTERFACE") {
                ElementReader reader(e, model.diagnostics, options.limits);
                reader.warning("TrackBodyID", "no BODY has the ID \"" + model.trackBodyID +
                                                  "\"; the viewers will not track");
                break;
            }
    }
    if (const auto &first = ctx.firstBeforeGlobalConversion)
        noteCorrection(model, Correction::GlobalFirst, first->location, first->element, first->id,
                       first->attribute);
    if (!model.diagnostics.hasErrors())
        noteCorrections(model);
    // IOCONTROL SanityCheckLeft/Right/Axis: warnings only, on the model as parsed.
    if (!model.sanityCheckAxis.empty())
        checkLeftRightSymmetry(model, options.sanityTolerance.value_or(model.sanityCheckTolerance));
}

} // namespace

ModelDescription parseModelText(const std::string &text, const std::string &fileName,
                                const ParseOptions &options)
{
    ModelDescription model;
    model.fileName = fileName;
    model.document = readXmlText(text, fileName, options.limits, model.diagnostics);
    if (!model.diagnostics.hasErrors())
        parseDocument(model, options);
    return model;
}

ModelDescription parseModelFile(const std::string &path, const ParseOptions &options)
{
    ModelDescription model;
    model.fileName = path;
    model.document = readXmlFile(path, options.limits, model.diagnostics);
    if (!model.diagnostics.hasErrors())
        parseDocument(model, options);
    return model;
}

} // namespace gaitsym
