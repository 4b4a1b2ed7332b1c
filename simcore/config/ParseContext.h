// SPDX-License-Identifier: GPL-3.0-or-later
// ParseContext: state shared by the element parsers while one file is read: the ID registry,
// the starting-pose frames of the bodies and markers seen so far, and the string grammar of
// positions, directions and orientations that refer to them.
#pragma once

#include "ElementReader.h"
#include "ModelDescription.h"

#include <map>
#include <set>

namespace gaitsym {

// A body's (or marker's, or the world's) starting pose and velocity.
struct Frame {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d linearVelocity = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();

    Eigen::Vector3d pointToWorld(const Eigen::Vector3d &p) const
    {
        return position + orientation * p;
    }
    Eigen::Vector3d pointToLocal(const Eigen::Vector3d &p) const
    {
        return orientation.conjugate() * (p - position);
    }
};

// The element types whose IDs form separate name spaces (the order is GaitSym 2014's look-up
// order, used for dump names when IDs are shared).
inline const char *const kIdSpaces[] = {"BODY",   "JOINT",      "GEOM",     "MUSCLE",
                                        "DRIVER", "DATATARGET", "REPORTER", "MARKER",
                                        "CONTROLLER"};

class ParseContext {
public:
    ParseContext(ModelDescription &model, const ParseOptions &options);

    ModelDescription &model;
    DiagnosticList &diagnostics;
    const ParseOptions &options;
    bool oldStyleInputs = true;
    double integrationStepSize = 0; // known before any element is parsed (GLOBAL is read first)
    // The step size that converts spring and damping constants to ERP and CFM: GaitSym 2014's 0
    // for elements placed before GLOBAL (without the global-first correction), else GLOBAL's.
    double conversionStepSize = 0;
    // The first element before GLOBAL whose spring constants were converted with a step of 0.
    struct Cited {
        SourceLocation location;
        std::string element, id, attribute;
    };
    std::optional<Cited> firstBeforeGlobalConversion;
    // Meshes read for Density bodies by resolved path (each file is read once), or the error.
    std::map<std::string, std::pair<std::optional<TriangleMesh>, std::string>> meshes;

    // Every ID in the file by element type, with its location, to explain forward references.
    void prescan(const XmlDocument &document);
    // Checks the element's ID (present, unique within its type) and records it.
    bool registerId(ElementReader &reader, const std::string &space);

    // A reference to a BODY (or World when allowWorld). Returns false and reports otherwise.
    bool lookupBody(ElementReader &reader, const std::string &attribute, const std::string &name,
                    bool allowWorld, Frame &frame, std::string *bodyID = nullptr);
    bool bodyFrame(const std::string &id, Frame &frame) const;
    void addBodyFrame(const std::string &id, const Frame &frame) { m_bodies[id] = frame; }
    const MarkerDescription *findMarker(const std::string &id) const;

    // "x y z" (in bareFrame) or "BodyID x y z": a point in world coordinates.
    std::optional<Eigen::Vector3d> point(ElementReader &reader, const std::string &attribute,
                                         Need need, const Frame &bareFrame);
    // As point(), for a direction; the result is normalised and must not have zero length.
    std::optional<Eigen::Vector3d> direction(ElementReader &reader, const std::string &attribute,
                                             Need need, const Frame &bareFrame);
    // "w x y z" (in bareFrame) or "BodyID w x y z", with the angle-axis form: world orientation.
    std::optional<Eigen::Quaterniond> orientation(ElementReader &reader,
                                                  const std::string &attribute, Need need,
                                                  const Frame &bareFrame);
    // Warns once per element about a construct whose result differs from GaitSym 2014.
    void compatibilityWarning(ElementReader &reader, const std::string &attribute,
                              const std::string &what, const std::string &section);

    // Converts SpringConstant/DampingConstant style pairs to ERP and CFM (GLOBAL's formulas).
    struct ErpCfm {
        std::optional<double> erp, cfm;
    };
    ErpCfm erpCfm(ElementReader &reader, const std::string &erpName, const std::string &cfmName,
                  const std::string &springName, const std::string &dampingName);

private:
    // The attribute's tokens, its leading body reference (if any) resolved into frame and
    // first set to the first token after it. False when absent (and not needed) or invalid.
    bool referencedTokens(ElementReader &reader, const std::string &attribute, Need need,
                          const Frame &bareFrame, std::vector<std::string> &tokens, Frame &frame,
                          size_t &first);
    // Three numbers after an optional body reference, in that body's (or bareFrame's) frame.
    std::optional<Eigen::Vector3d> referencedVector(ElementReader &reader,
                                                    const std::string &attribute, Need need,
                                                    const Frame &bareFrame, Frame &frame);
    bool splitReference(ElementReader &reader, const std::string &attribute,
                        const std::vector<std::string> &tokens, const Frame &bareFrame,
                        Frame &frame, size_t &firstNumber);
    std::optional<Eigen::Vector3d> threeNumbers(ElementReader &reader, const std::string &attribute,
                                                const std::vector<std::string> &tokens,
                                                size_t first);

    std::map<std::string, Frame> m_bodies;
    std::map<std::string, std::map<std::string, SourceLocation>> m_seen;
    std::map<std::string, std::map<std::string, SourceLocation>> m_all;
};

// Per-element parsers; each adds to ctx.model and reports into ctx.diagnostics.
void parseGlobal(ParseContext &ctx, ElementReader &reader);
void parseIoControl(ParseContext &ctx, ElementReader &reader);
void parseEnvironment(ParseContext &ctx, ElementReader &reader);
void parseBody(ParseContext &ctx, ElementReader &reader, size_t elementIndex);
void parseMarker(ParseContext &ctx, ElementReader &reader);
void parseJoint(ParseContext &ctx, ElementReader &reader, size_t elementIndex);
void parseGeom(ParseContext &ctx, ElementReader &reader, size_t elementIndex);
void parseReporter(ParseContext &ctx, ElementReader &reader, size_t elementIndex);
void parseMuscle(ParseContext &ctx, ElementReader &reader, size_t elementIndex);
void parseDriver(ParseContext &ctx, ElementReader &reader, size_t elementIndex);
void parseController(ParseContext &ctx, ElementReader &reader, size_t elementIndex);
void parseDataTarget(ParseContext &ctx, ElementReader &reader, size_t elementIndex);

} // namespace gaitsym
