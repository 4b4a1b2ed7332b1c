// SPDX-License-Identifier: GPL-3.0-or-later
// Parsers for BODY and MARKER: mass properties, the starting pose in every string form of the
// manual, velocities, bounds, damping and the graphics attributes.
#include "ParseContext.h"
#include "StringGrammar.h"
#include "mesh/MassProperties.h"

#include <Eigen/Eigenvalues>

#include <cctype>
#include <filesystem>

namespace gaitsym {

namespace {

bool startsWithLetter(const std::string &token)
{
    return !token.empty() && std::isalpha(static_cast<unsigned char>(token[0])) &&
           !parseNumber(token, true);
}

// BODY Quaternion: "w x y z", "angle[d|r] x y z", "BodyID ...", or "MarkerID".
std::optional<Eigen::Quaterniond> bodyOrientation(ParseContext &ctx, ElementReader &r)
{
    auto text = r.text("Quaternion", Need::Required);
    if (!text)
        return std::nullopt;
    auto tokens = tokenize(*text);
    if (tokens.size() == 1 && startsWithLetter(tokens[0])) {
        if (const MarkerDescription *m = ctx.findMarker(tokens[0]))
            return m->worldOrientation;
        r.error("Quaternion", "unknown MARKER ID \"" + tokens[0] +
                                  "\": a single name must be an earlier MARKER");
        return std::nullopt;
    }
    return ctx.orientation(r, "Quaternion", Need::Required, Frame());
}

// BODY Position: "x y z", "BodyID x y z", "BodyID x1 y1 z1 x2 y2 z2", "MarkerID" or
// "Marker1 Marker2". The orientation is already known (it is read first).
std::optional<Eigen::Vector3d> bodyPosition(ParseContext &ctx, ElementReader &r,
                                            const Eigen::Quaterniond &orientation)
{
    auto text = r.text("Position", Need::Required);
    if (!text)
        return std::nullopt;
    auto tokens = tokenize(*text);
    if (tokens.empty()) {
        r.error("Position", "expected 3 numbers or a position string, found an empty value");
        return std::nullopt;
    }
    if (!startsWithLetter(tokens[0]))
        return ctx.point(r, "Position", Need::Required, Frame());

    if (tokens.size() == 1) {
        if (const MarkerDescription *m = ctx.findMarker(tokens[0]))
            return m->worldPosition;
        r.error("Position", "\"" + tokens[0] +
                                "\" is not an earlier MARKER, and a BODY reference needs 3 or 6 "
                                "numbers after it");
        return std::nullopt;
    }
    if (tokens.size() == 2 && startsWithLetter(tokens[1])) {
        const MarkerDescription *m1 = ctx.findMarker(tokens[0]);
        const MarkerDescription *m2 = ctx.findMarker(tokens[1]);
        if (!m1 || !m2) {
            r.error("Position", "expected two earlier MARKER IDs, found \"" + *text + "\"");
            return std::nullopt;
        }
        // The second marker's coordinates are taken in this body's frame and placed on the
        // first marker (GaitSym 2014 put the body at the origin here).
        Frame markerBody;
        Eigen::Vector3d local = m2->worldPosition;
        if (!m2->bodyID.empty() && ctx.bodyFrame(m2->bodyID, markerBody))
            local = markerBody.pointToLocal(m2->worldPosition);
        ctx.compatibilityWarning(r, "Position",
                                 "a two-marker Position places marker " + m2->id + " on marker " +
                                     m1->id,
                                 "Two-marker body positions");
        return Eigen::Vector3d(m1->worldPosition - orientation * local);
    }

    Frame frame;
    if (!ctx.lookupBody(r, "Position", tokens[0], true, frame))
        return std::nullopt;
    const size_t n = tokens.size() - 1;
    if (n < 3 || n == 4 || n == 5) {
        r.error("Position", "expected 3 numbers (a point in " + tokens[0] +
                                "'s frame) or 6 numbers (a point on " + tokens[0] +
                                " and the point on this body that meets it) after the body ID, "
                                "found " +
                                std::to_string(n));
        return std::nullopt;
    }
    std::vector<double> v;
    for (size_t i = 1; i < tokens.size() && i <= 6; ++i) {
        auto x = parseNumber(tokens[i]);
        if (!x) {
            r.error("Position", "expected a finite number, found \"" + tokens[i] + "\"");
            return std::nullopt;
        }
        v.push_back(*x);
    }
    if (n > 6)
        r.warning("Position", "expected 6 numbers after the body ID, found " + std::to_string(n) +
                                  "; the extra values are ignored");
    const Eigen::Vector3d p1(v[0], v[1], v[2]);
    if (n == 3)
        return frame.pointToWorld(p1);
    const Eigen::Vector3d p2(v[3], v[4], v[5]);
    return Eigen::Vector3d(frame.pointToWorld(p1) - orientation * p2);
}

// BODY LinearVelocity / AngularVelocity: "x y z" (world) or "BodyID x y z" (in BodyID's axes,
// with BodyID's own velocity added, as GaitSym 2014 does).
std::optional<Eigen::Vector3d> bodyVelocity(ParseContext &ctx, ElementReader &r,
                                            const std::string &attribute, bool angular)
{
    auto text = r.text(attribute, Need::Required);
    if (!text)
        return std::nullopt;
    auto tokens = tokenize(*text);
    if (!tokens.empty() && startsWithLetter(tokens[0])) {
        Frame frame;
        if (!ctx.lookupBody(r, attribute, tokens[0], true, frame))
            return std::nullopt;
        auto local = ctx.point(r, attribute, Need::Required, Frame());
        if (!local)
            return std::nullopt;
        // point() already rotated and offset by the frame; undo the offset.
        Eigen::Vector3d rotated = *local - frame.position;
        return Eigen::Vector3d(rotated + (angular ? frame.angularVelocity : frame.linearVelocity));
    }
    return r.vector3(attribute, Need::Required);
}

// Density > 0: mass, centre of mass and inertia from the GraphicFile mesh (behaviour notes
// section 6). The mesh is in world coordinates; the body goes to its centre of mass with
// identity orientation, and Offset becomes minus that point so the mesh draws in place.
bool bodyFromMesh(ParseContext &ctx, ElementReader &r, BodyDescription &b)
{
    if (b.graphicFile.empty()) {
        r.error("Density", "Density > 0 computes the mass properties from the GraphicFile mesh, "
                           "but this BODY has no GraphicFile: give one, or set Density=\"-1\" "
                           "and give Mass and MOI");
        return false;
    }
    std::vector<std::string> tried;
    const std::string modelFolder =
        std::filesystem::path(ctx.model.fileName).parent_path().string();
    auto path = resolveMeshPath(b.graphicFile, ctx.options.graphicsRoot, modelFolder, &tried);
    if (!path) {
        std::string places;
        for (const auto &t : tried)
            places += (places.empty() ? "" : ", ") + t;
        r.error("GraphicFile", "cannot find the mesh file \"" + b.graphicFile +
                                   "\" needed for Density (looked for " + places + ")");
        return false;
    }
    auto cached = ctx.meshes.find(*path);
    if (cached == ctx.meshes.end()) {
        std::string error;
        auto mesh = loadTriangleMesh(*path, ctx.options.meshLimits, error);
        cached = ctx.meshes.emplace(*path, std::make_pair(std::move(mesh), error)).first;
    }
    if (!cached->second.first) {
        r.error("GraphicFile", cached->second.second);
        return false;
    }
    TriangleMesh mesh = *cached->second.first;
    mesh.scale(b.scale);
    if (b.clockwise)
        mesh.reverseWinding();
    if (b.badMesh)
        r.warning("BadMesh", "BadMesh doubles the triangles for drawing only; the mass "
                             "properties use the mesh as it is");

    const std::string flip = b.clockwise ? "false" : "true";
    const std::string what = "the mesh \"" + *path + "\" of BODY \"" + b.id + "\"";
    const MeshClosure closure = checkClosure(mesh);
    if (!closure.closed()) {
        r.error("GraphicFile", what +
                                   " is not a closed, consistently wound surface, so it "
                                   "encloses no definite volume: " +
                                   closure.describe() +
                                   ". Density needs a closed triangle mesh; if the winding is "
                                   "mixed, repair it, or try Clockwise=\"" +
                                   flip + "\"");
        return false;
    }
    if (closure.pinchedEdges)
        r.warning("GraphicFile", what + " touches itself along " +
                                     std::to_string(closure.pinchedEdges) +
                                     " edge(s) (more than two triangles, in opposite pairs); the "
                                     "volume is still well defined");
    const MassProperties mp = computeMassProperties(mesh, b.density);
    if (!(mp.volume > 0)) {
        r.error("GraphicFile", what + " encloses a volume of " + formatNumber(mp.volume) +
                                   " m^3 (after Scale and Clockwise): its triangles are wound "
                                   "clockwise seen from outside. Try Clockwise=\"" +
                                   flip + "\"");
        return false;
    }
    b.mass = mp.mass;
    b.inertia = mp.inertia;
    b.position = mp.centreOfMass;
    b.orientation = Eigen::Quaterniond::Identity();
    b.offset = -mp.centreOfMass;
    return true;
}

} // namespace

void parseBody(ParseContext &ctx, ElementReader &r, size_t elementIndex)
{
    if (!ctx.registerId(r, "BODY"))
        return;
    BodyDescription b;
    b.id = r.id();
    b.location = r.location();
    b.elementIndex = elementIndex;
    bool ok = true;

    if (auto d = r.number("Density", Need::Optional))
        b.density = *d;
    // With Density > 0, Mass, MOI, Position and Quaternion are replaced from the mesh (GaitSym
    // 2014 required them all the same; here they may be left out).
    const bool massFromMesh = b.density > 0;
    if (massFromMesh) {
        for (const char *name : {"Mass", "MOI", "Position", "Quaternion"})
            r.accept(name);
    } else if (auto m = r.number("Mass", Need::Required)) {
        if (*m <= 0) {
            r.error("Mass", "expected a mass greater than zero, found " + formatNumber(*m));
            ok = false;
        } else {
            b.mass = *m;
        }
    } else {
        ok = false;
    }
    if (massFromMesh) {
        // Mass and MOI come from the mesh below.
    } else if (auto moi = r.numbers("MOI", 6, Need::Required)) {
        const auto &I = *moi;
        Eigen::Matrix3d inertia;
        inertia << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
        const Eigen::Vector3d principal = solver.eigenvalues();
        const bool positive = principal.minCoeff() > 0;
        // A rigid body's principal moments also obey the triangle inequality.
        const bool triangle = principal[0] + principal[1] >= principal[2] * (1 - 1e-9) &&
                              principal[0] + principal[2] >= principal[1] * (1 - 1e-9) &&
                              principal[1] + principal[2] >= principal[0] * (1 - 1e-9);
        if (!positive) {
            r.error("MOI", "the inertia tensor (I11 I22 I33 I12 I13 I23) is not positive "
                           "definite: its principal moments are " +
                               formatVector(principal));
            ok = false;
        } else if (!triangle) {
            r.error("MOI", "the principal moments " + formatVector(principal) +
                               " break the triangle inequality, so no rigid body has them");
            ok = false;
        } else {
            b.inertia = inertia;
        }
    } else {
        ok = false;
    }

    std::optional<Eigen::Quaterniond> q = Eigen::Quaterniond::Identity();
    std::optional<Eigen::Vector3d> p = Eigen::Vector3d::Zero();
    if (!massFromMesh) {
        q = bodyOrientation(ctx, r);
        if (q)
            b.orientation = *q;
        p = bodyPosition(ctx, r, b.orientation);
        if (p)
            b.position = *p;
    }
    auto lv = bodyVelocity(ctx, r, "LinearVelocity", false);
    if (lv)
        b.linearVelocity = *lv;
    auto av = bodyVelocity(ctx, r, "AngularVelocity", true);
    if (av)
        b.angularVelocity = *av;
    ok = ok && q && p && lv && av;

    if (auto v = r.vector3("PositionLowBound", Need::Optional))
        b.positionLowBound = *v;
    if (auto v = r.vector3("PositionHighBound", Need::Optional))
        b.positionHighBound = *v;
    if (auto v = r.vector3("LinearVelocityLowBound", Need::Optional))
        b.linearVelocityLowBound = *v;
    if (auto v = r.vector3("LinearVelocityHighBound", Need::Optional))
        b.linearVelocityHighBound = *v;
    for (int i = 0; i < 3; ++i) {
        if (b.positionLowBound[i] > b.positionHighBound[i])
            r.error("PositionLowBound", "the low bound is above the high bound");
        if (b.linearVelocityLowBound[i] > b.linearVelocityHighBound[i])
            r.error("LinearVelocityLowBound", "the low bound is above the high bound");
    }
    auto nonNegative = [&](const char *name, std::optional<double> &target) {
        if (auto v = r.number(name, Need::Optional)) {
            if (*v < 0)
                r.error(name, "expected a value of zero or more, found " + formatNumber(*v));
            else
                target = *v;
        }
    };
    nonNegative("LinearDamping", b.linearDamping);
    nonNegative("AngularDamping", b.angularDamping);
    nonNegative("LinearDampingThreshold", b.linearDampingThreshold);
    nonNegative("AngularDampingThreshold", b.angularDampingThreshold);
    nonNegative("MaxAngularSpeed", b.maxAngularSpeed);

    if (auto v = r.text("GraphicFile", Need::Optional))
        b.graphicFile = trim(*v);
    if (auto v = r.text("Scale", Need::Optional)) {
        auto tokens = tokenize(*v);
        if (tokens.size() == 1) {
            if (auto s = parseNumber(tokens[0]))
                b.scale = Eigen::Vector3d::Constant(*s);
            else
                r.error("Scale", "expected a number, found \"" + tokens[0] + "\"");
        } else if (auto s = r.vector3("Scale", Need::Optional)) {
            b.scale = *s;
        }
    }
    if (auto v = r.vector3("Offset", Need::Optional))
        b.offset = *v;
    if (auto v = r.boolean("Clockwise", Need::Optional))
        b.clockwise = *v;
    if (auto v = r.boolean("BadMesh", Need::Optional))
        b.badMesh = *v;
    if (auto v = r.number("VerticesAsSpheresRadius", Need::Optional))
        b.verticesAsSpheresRadius = *v;
    if (massFromMesh)
        ok = bodyFromMesh(ctx, r, b) && ok;

    Frame frame;
    frame.position = b.position;
    frame.orientation = b.orientation;
    frame.linearVelocity = b.linearVelocity;
    frame.angularVelocity = b.angularVelocity;
    ctx.addBodyFrame(b.id, frame);
    (void)ok;
    ctx.model.bodies.push_back(std::move(b));
}

void parseMarker(ParseContext &ctx, ElementReader &r)
{
    if (!ctx.registerId(r, "MARKER"))
        return;
    MarkerDescription m;
    m.id = r.id();
    m.location = r.location();
    Frame body;
    if (auto name = r.text("BodyID", Need::Required)) {
        if (!ctx.lookupBody(r, "BodyID", trim(*name), true, body, &m.bodyID))
            return;
    } else {
        return;
    }
    if (r.has("Position")) {
        if (auto p = ctx.point(r, "Position", Need::Optional, Frame()))
            m.worldPosition = *p;
    } else {
        m.worldPosition = body.position;
    }
    if (r.has("Quaternion")) {
        if (auto q = ctx.orientation(r, "Quaternion", Need::Optional, Frame()))
            m.worldOrientation = *q;
    } else {
        m.worldOrientation = body.orientation;
    }
    ctx.model.markers.push_back(std::move(m));
}

} // namespace gaitsym
