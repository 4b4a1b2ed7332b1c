// SPDX-License-Identifier: GPL-3.0-or-later
// MirrorElements: each attribute of a mirrored element is rewritten by the kind the attribute
// schema gives it (IDs and references renamed; points, directions and orientations mirrored in
// the frame they are written in; angles negated, stops swapped), with the few attributes whose
// kind does not say enough (inertia, bounds, mesh scale, velocities, wrapping cylinders, driver
// phases) named. Values are written in the form they were given in, as short as reads back the
// same; everything else in the element's text is kept as it was.
#include "MirrorElements.h"

#include "AttributeSchema.h"
#include "Mirror.h"
#include "StringGrammar.h"

#include <QString>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

namespace gaitsym {

namespace {

using Key = std::pair<std::string, std::string>; // kind, ID

// The shortest text that reads back as the same number; "0" for either zero.
std::string number(double value)
{
    if (value == 0)
        return "0";
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string numbers(const double *values, int count)
{
    std::string s;
    for (int i = 0; i < count; ++i)
        s += (i ? " " : "") + number(values[i]);
    return s;
}

std::string vectorText(const Eigen::Vector3d &v)
{
    return numbers(v.data(), 3);
}

std::string quaternionText(const Eigen::Quaterniond &q)
{
    const double v[4] = {q.w(), q.x(), q.y(), q.z()};
    return numbers(v, 4);
}

bool startsWithName(const std::string &token)
{
    return !token.empty() && std::isalpha(static_cast<unsigned char>(token[0])) &&
           !parseNumber(token, true);
}

bool endsWithAngleUnit(const std::string &token)
{
    const char c = token.empty() ? 0 : token.back();
    return c == 'd' || c == 'D' || c == 'r' || c == 'R';
}

// An angle token negated in its own unit ("35d" becomes "-35d").
std::optional<std::string> negatedAngle(const std::string &token)
{
    const std::string t = trim(token);
    const bool unit = endsWithAngleUnit(t);
    auto v = parseNumber(unit ? t.substr(0, t.size() - 1) : t);
    if (!v)
        return std::nullopt;
    return number(-*v) + (unit ? t.substr(t.size() - 1) : "");
}

// A phase (a fraction of a cycle, 0 to 1) moved on by `offset` cycles, back into [0, 1).
double shiftedPhase(double phase, double offset)
{
    double p = std::fmod(phase + offset, 1.0);
    if (p < 0)
        p += 1;
    return p >= 1 ? p - 1 : p;
}

// The attribute that holds the other end of a stop or limit pair ("ParamLoStop2" and
// "ParamHiStop2"), or empty.
std::string partnerOf(const std::string &name)
{
    static const std::pair<const char *, const char *> pairs[] = {
        {"ParamLoStop", "ParamHiStop"},
        {"LoStopTorqueLimit", "HiStopTorqueLimit"},
        {"PositionLowBound", "PositionHighBound"},
        {"LinearVelocityLowBound", "LinearVelocityHighBound"}};
    for (const auto &[a, b] : pairs)
        for (const auto &[from, to] : {std::pair{a, b}, std::pair{b, a}}) {
            const std::string f = from;
            if (name.size() >= f.size() && iequals(name.substr(0, f.size()), f))
                return to + name.substr(f.size());
        }
    return {};
}

// A body's (or the world's) starting pose and velocity.
struct Pose {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d linearVelocity = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
};

Pose poseOf(const BodyDescription &b)
{
    return {b.position, b.orientation, b.linearVelocity, b.angularVelocity};
}

// How values written in one body's frame are written in its mirror's: coordinate by
// coordinate when the mirror's frame is the exact mirror of the body's (the world, or a body
// mirrored in the same command), else through world coordinates and the mirror's own pose.
struct FrameMap {
    std::string mirroredId; // empty: the world
    bool exact = true;
    Pose from, to;
};

// What every element of one command shares.
struct Input {
    Input(const std::string &t, const ModelDescription &m, const MirrorOptions &o)
        : text(t), utf16(QString::fromUtf8(t.data(), qsizetype(t.size()))), model(m),
          doc(m.document), options(o), mirror(o.axis)
    {
        for (size_t i = 0; i < doc.elements.size(); ++i)
            firstOf.emplace(Key{doc.elements[i].name, elementIdOf(doc.elements[i])}, i);
    }

    std::string mirrored(const std::string &name) const
    {
        return mirrorName(name, options.left, options.right);
    }
    // An element of one of `kinds` called `id` in the model, or a source of that kind whose
    // mirror `id` is.
    bool names(const std::vector<std::string> &kinds, const std::string &id) const
    {
        for (const auto &k : kinds)
            if (firstOf.count({k, id}) || sources.count({k, mirrored(id)}))
                return true;
        return false;
    }

    const std::string &text;
    const QString utf16;
    const ModelDescription &model;
    const XmlDocument &doc;
    const MirrorOptions &options;
    Mirror mirror;
    std::map<Key, size_t> firstOf;
    std::set<Key> sources; // mirrored together
};

// OldStyleInputs in force at a text position (GaitSym 2014's default: true).
bool oldStyleAt(const Input &in, std::int64_t position)
{
    bool old = true;
    for (const auto &e : in.doc.elements) {
        if (e.range.begin >= position)
            break;
        if (e.name != "IOCONTROL")
            continue;
        for (const auto &a : e.attributes)
            if (iequals(a.name, "OldStyleInputs"))
                if (auto v = parseBoolean(a.value))
                    old = *v;
    }
    return old;
}

// One element's mirror.
class ElementMirror {
public:
    ElementMirror(const Input &in, size_t index)
        : m_in(in), m_m(in.mirror), m_e(in.doc.elements[index]),
          m_description(findElementDescription(m_e.name)), m_id(elementIdOf(m_e)),
          m_type(value("Type")), m_strap(value("Strap")), m_old(oldStyleAt(in, m_e.range.begin))
    {
    }

    std::optional<std::string> run(std::string &problem)
    {
        if (!m_description || !isMirrorable(m_e.name))
            return fail(problem, m_e.name + " elements are not mirrored");
        if (m_e.name == "BODY")
            prepareMesh();
        if (m_e.name == "DRIVER" && !checkDriver())
            return fail(problem, m_problem);
        for (size_t i = 0; i < m_e.attributes.size() && m_problem.empty(); ++i)
            if (!m_done.count(i))
                attribute(i);
        if (m_e.name == "BODY" && m_flipMesh && m_problem.empty()) {
            if (!has("Scale"))
                append("Scale", vectorText(m_m.meshScale(Eigen::Vector3d::Ones())));
            if (!has("Clockwise"))
                append("Clockwise", "true");
        }
        if (m_e.name == "DRIVER" && m_type == "Cyclic" && !has("PhaseDelay")) {
            const double phase = shiftedPhase(0, m_in.options.phaseOffset);
            if (phase != 0)
                append("PhaseDelay", number(phase));
        }
        if (!m_problem.empty())
            return fail(problem, m_problem);
        return assemble();
    }

private:
    std::optional<std::string> fail(std::string &problem, const std::string &why)
    {
        problem = m_e.name + " " + m_id + ": " + why;
        return std::nullopt;
    }

    const XmlAttribute *find(const std::string &name) const
    {
        for (const auto &a : m_e.attributes)
            if (iequals(a.name, name))
                return &a;
        return nullptr;
    }
    bool has(const std::string &name) const { return find(name) != nullptr; }
    std::string value(const std::string &name) const
    {
        const XmlAttribute *a = find(name);
        return a ? trim(a->value) : std::string();
    }
    size_t indexOf(const std::string &name) const
    {
        for (size_t i = 0; i < m_e.attributes.size(); ++i)
            if (iequals(m_e.attributes[i].name, name))
                return i;
        return m_e.attributes.size();
    }

    void set(size_t i, const std::string &newValue) { m_values[i] = newValue; }
    void rename(size_t i, const std::string &newName) { m_names[i] = newName; }
    void append(const std::string &name, const std::string &newValue)
    {
        m_appended.emplace_back(name, newValue);
    }
    void problem(const std::string &attribute, const std::string &why)
    {
        if (m_problem.empty())
            m_problem = attribute + ": " + why;
    }

    // The frame bare numbers of a position-like attribute are in: a body's ID, or empty for
    // the world (as the parser reads them, OldStyleInputs included).
    std::string bareFrame(const std::string &name) const
    {
        const std::string &kind = m_e.name;
        std::string body;
        if (kind == "JOINT") {
            if (iequals(name, "Body2HingeAnchor") || iequals(name, "Body2BallAnchor") ||
                iequals(name, "Body2HingeAxis"))
                body = value("Body2ID");
            else if (m_type == "AMotor")
                body.clear();
            else if (m_old)
                body = value("Body1ID");
        } else if (kind == "GEOM") {
            if (m_old)
                body = value("BodyID");
        } else if (kind == "MUSCLE" && m_old) {
            if (iequals(name, "Origin"))
                body = value("OriginBodyID");
            else if (iequals(name, "Insertion"))
                body = value("InsertionBodyID");
            else if (iequals(name, "MidPoint"))
                body = value("MidPointBodyID");
            else if (attributeNameMatches("ViaPoint#", name)) {
                const std::string n = name.substr(8);
                body = has("ViaPointBody" + n) ? value("ViaPointBody" + n)
                                               : value("ViaPoint" + n + "BodyID");
            } else if (name.size() >= 8 && iequals(name.substr(0, 8), "Cylinder"))
                body = value("CylinderBodyID");
        }
        return body == "World" ? std::string() : body;
    }

    std::optional<FrameMap> frameMap(const std::string &attribute, const std::string &body)
    {
        FrameMap map;
        if (body.empty() || body == "World") {
            map.mirroredId = body.empty() ? "" : "World";
            return map;
        }
        map.mirroredId = m_in.mirrored(body);
        if (m_in.sources.count({"BODY", body}))
            return map;
        const BodyDescription *from = m_in.model.findBody(body);
        const BodyDescription *to = m_in.model.findBody(map.mirroredId);
        if (!from || !to) {
            problem(attribute, "names BODY " + body + ", whose mirror " + map.mirroredId +
                                   " is not in the model: mirror " + body + " too");
            return std::nullopt;
        }
        map.exact = false;
        map.from = poseOf(*from);
        map.to = poseOf(*to);
        return map;
    }

    Eigen::Vector3d mapPoint(const FrameMap &f, const Eigen::Vector3d &local) const
    {
        if (f.exact)
            return m_m.point(local);
        // R'ᵀ (M (p + R l) − p'), with the rotation and the translation apart, so that a
        // coordinate in which the two frames agree comes out as exactly as it went in.
        return f.to.orientation.conjugate() * m_m.point(f.from.orientation * local) +
               f.to.orientation.conjugate() * (m_m.point(f.from.position) - f.to.position);
    }
    Eigen::Vector3d mapVector(const FrameMap &f, const Eigen::Vector3d &local, bool axial) const
    {
        auto mirror = [&](const Eigen::Vector3d &v) { return axial ? m_m.axial(v) : m_m.point(v); };
        if (f.exact)
            return mirror(local);
        return f.to.orientation.conjugate() * mirror(f.from.orientation * local);
    }
    // A BODY velocity after a body ID: in that body's axes, that body's velocity added.
    Eigen::Vector3d mapVelocity(const FrameMap &f, const Eigen::Vector3d &local, bool angular) const
    {
        auto mirror = [&](const Eigen::Vector3d &v) {
            return angular ? m_m.axial(v) : m_m.point(v);
        };
        if (f.exact)
            return mirror(local);
        const Eigen::Vector3d &from = angular ? f.from.angularVelocity : f.from.linearVelocity;
        const Eigen::Vector3d &to = angular ? f.to.angularVelocity : f.to.linearVelocity;
        return f.to.orientation.conjugate() * mirror(f.from.orientation * local) +
               f.to.orientation.conjugate() * (mirror(from) - to);
    }
    Eigen::Quaterniond mapOrientation(const FrameMap &f, const Eigen::Quaterniond &q,
                                      bool axialZ) const
    {
        auto mirror = [&](const Eigen::Quaterniond &r) {
            return axialZ ? m_m.axialZOrientation(r) : m_m.orientation(r);
        };
        if (f.exact)
            return mirror(q);
        return (f.to.orientation.conjugate() * mirror(f.from.orientation * q.normalized()))
            .normalized();
    }

    // "[BodyID] x y z ..." split into its frame and its numbers.
    struct Split {
        std::string frame; // empty: bare (in `bare`)
        bool prefixed = false;
        std::vector<std::string> rest;
    };
    Split split(const std::string &text, const std::string &bare) const
    {
        Split s;
        auto tokens = tokenize(text);
        if (!tokens.empty() && startsWithName(tokens[0])) {
            s.prefixed = true;
            s.frame = tokens[0];
            tokens.erase(tokens.begin());
        } else {
            s.frame = bare;
        }
        s.rest = tokens;
        return s;
    }
    std::optional<Eigen::Vector3d> three(const std::string &attribute,
                                         const std::vector<std::string> &tokens, size_t first = 0)
    {
        if (tokens.size() < first + 3) {
            problem(attribute, "expected 3 numbers");
            return std::nullopt;
        }
        Eigen::Vector3d v;
        for (int i = 0; i < 3; ++i) {
            auto x = parseNumber(tokens[first + size_t(i)]);
            if (!x) {
                problem(attribute, "\"" + tokens[first + size_t(i)] + "\" is not a number");
                return std::nullopt;
            }
            v[i] = *x;
        }
        return v;
    }
    std::string withPrefix(const Split &s, const FrameMap &f, const std::string &numbersText) const
    {
        return s.prefixed ? (f.mirroredId.empty() ? "World" : f.mirroredId) + " " + numbersText
                          : numbersText;
    }

    void point(size_t i)
    {
        const XmlAttribute &a = m_e.attributes[i];
        const Split s = split(a.value, bareFrame(a.name));
        auto f = frameMap(a.name, s.frame);
        auto v = f ? three(a.name, s.rest) : std::nullopt;
        if (v)
            set(i, withPrefix(s, *f, vectorText(mapPoint(*f, *v))));
    }

    void direction(size_t i, bool axial)
    {
        const XmlAttribute &a = m_e.attributes[i];
        const Split s = split(a.value, bareFrame(a.name));
        auto f = frameMap(a.name, s.frame);
        auto v = f ? three(a.name, s.rest) : std::nullopt;
        if (v)
            set(i, withPrefix(s, *f, vectorText(mapVector(*f, *v, axial))));
    }

    void orientation(size_t i, bool axialZ)
    {
        const XmlAttribute &a = m_e.attributes[i];
        const Split s = split(a.value, bareFrame(a.name));
        auto f = frameMap(a.name, s.frame);
        if (!f)
            return;
        if (s.rest.size() < 4) {
            problem(a.name, "expected 4 numbers");
            return;
        }
        // An angle and an axis stay so where the axis can simply be mirrored.
        if (f->exact && !axialZ && endsWithAngleUnit(s.rest[0])) {
            if (auto axis = three(a.name, s.rest, 1))
                set(i, withPrefix(s, *f, s.rest[0] + " " + vectorText(m_m.axial(*axis))));
            return;
        }
        std::string why;
        auto q = parseQuaternionTokens(s.rest, why);
        if (!q) {
            problem(a.name, why);
            return;
        }
        if (f->exact && !endsWithAngleUnit(s.rest[0])) {
            // As written, unnormalised: the sign changes are exact.
            double raw[4];
            for (int k = 0; k < 4; ++k)
                raw[k] = *parseNumber(s.rest[size_t(k)]);
            q = Eigen::Quaterniond(raw[0], raw[1], raw[2], raw[3]);
        }
        set(i, withPrefix(s, *f, quaternionText(mapOrientation(*f, *q, axialZ))));
    }

    void reference(size_t i, const AttributeDescription &d)
    {
        const XmlAttribute &a = m_e.attributes[i];
        const std::string id = trim(a.value);
        if (id.empty() || id == "World")
            return;
        const std::string mirrored = m_in.mirrored(id);
        if (mirrored == id)
            return;
        if (!m_in.names(d.words, mirrored)) {
            problem(a.name, "names " + id + ", whose mirror " + mirrored +
                                " is not in the model: mirror " + id + " too");
            return;
        }
        set(i, mirrored);
    }

    // A stop or limit about an axis mirrored as a point: [lo, hi] becomes [-hi, -lo], each
    // end written where the other was (or renamed, when only one end is given).
    void swappedNegated(size_t i, bool angle)
    {
        const XmlAttribute &a = m_e.attributes[i];
        const std::string partner = partnerOf(a.name);
        const XmlAttribute *p = find(partner);
        const std::string source = trim(p ? p->value : a.value);
        std::optional<std::string> negated;
        if (angle) {
            negated = negatedAngle(source);
        } else if (auto v = parseNumber(source, true)) {
            negated = number(-*v);
        }
        if (!negated) {
            problem(p ? partner : a.name, "\"" + source + "\" is not a number");
            return;
        }
        set(i, *negated);
        if (!p)
            rename(i, partner);
    }

    // World bounds: coordinate k of the pair becomes [-high_k, -low_k]. An end not given is
    // unbounded, written as the largest finite number.
    void bounds(size_t i)
    {
        const XmlAttribute &a = m_e.attributes[i];
        const bool isLow = a.name.find("Low") != std::string::npos;
        const std::string lowName = isLow ? a.name : partnerOf(a.name);
        const std::string highName = isLow ? partnerOf(a.name) : a.name;
        const double big = std::numeric_limits<double>::max();
        Eigen::Vector3d low = Eigen::Vector3d::Constant(-big),
                        high = Eigen::Vector3d::Constant(big);
        for (auto [name, target] : {std::pair{lowName, &low}, std::pair{highName, &high}})
            if (has(name)) {
                auto v = three(name, tokenize(value(name)));
                if (!v)
                    return;
                *target = *v;
            }
        const auto [l, h] = m_m.bounds(low, high);
        for (auto [name, v] : {std::pair{lowName, l}, std::pair{highName, h}}) {
            const size_t at = indexOf(name);
            if (at < m_e.attributes.size()) {
                set(at, vectorText(v));
                m_done.insert(at);
            } else {
                append(name, vectorText(v));
            }
        }
    }

    // BODY Position in every form: world numbers, a point of another body (with a point of
    // this one on it), or markers (written as the mirrored world position).
    void bodyPosition(size_t i)
    {
        const XmlAttribute &a = m_e.attributes[i];
        const auto tokens = tokenize(a.value);
        const bool named = !tokens.empty() && startsWithName(tokens[0]);
        if (named && (tokens.size() == 1 || (tokens.size() == 2 && startsWithName(tokens[1])))) {
            if (const BodyDescription *b = m_in.model.findBody(m_id))
                set(i, vectorText(m_m.point(b->position)));
            return;
        }
        if (!named || tokens.size() < 7) {
            point(i);
            return;
        }
        auto f = frameMap(a.name, tokens[0]);
        auto p1 = f ? three(a.name, tokens, 1) : std::nullopt;
        auto p2 = p1 ? three(a.name, tokens, 4) : std::nullopt;
        if (p2)
            set(i, (f->mirroredId.empty() ? "World" : f->mirroredId) + " " +
                       vectorText(mapPoint(*f, *p1)) + " " + vectorText(m_m.point(*p2)));
    }

    void bodyOrientation(size_t i)
    {
        const auto tokens = tokenize(m_e.attributes[i].value);
        if (tokens.size() == 1 && startsWithName(tokens[0])) {
            if (const BodyDescription *b = m_in.model.findBody(m_id))
                set(i, quaternionText(m_m.orientation(b->orientation)));
            return;
        }
        orientation(i, false);
    }

    void bodyVelocity(size_t i, bool angular)
    {
        const XmlAttribute &a = m_e.attributes[i];
        const Split s = split(a.value, "");
        auto f = frameMap(a.name, s.frame);
        auto v = f ? three(a.name, s.rest) : std::nullopt;
        if (v)
            set(i, withPrefix(s, *f, vectorText(mapVelocity(*f, *v, angular))));
    }

    // A BODY's mesh: the file named with Left and Right swapped where there is one, else the
    // same mesh drawn mirrored (the scale negated on the axis, the winding reversed).
    void prepareMesh()
    {
        const std::string file = value("GraphicFile");
        if (file.empty())
            return;
        const std::string mirrored = m_in.mirrored(file);
        const std::string folder =
            std::filesystem::path(m_in.model.fileName).parent_path().string();
        if (mirrored != file && resolveMeshPath(mirrored, m_in.options.graphicsRoot, folder))
            m_mirroredMesh = mirrored;
        else
            m_flipMesh = true;
    }

    void mesh(size_t i)
    {
        const XmlAttribute &a = m_e.attributes[i];
        if (iequals(a.name, "GraphicFile")) {
            if (!m_mirroredMesh.empty())
                set(i, m_mirroredMesh);
        } else if (iequals(a.name, "Scale") && m_flipMesh) {
            const auto tokens = tokenize(a.value);
            Eigen::Vector3d scale;
            if (tokens.size() == 1 && parseNumber(tokens[0])) {
                scale.setConstant(*parseNumber(tokens[0]));
            } else if (auto v = three(a.name, tokens)) {
                scale = *v;
            } else {
                return;
            }
            set(i, vectorText(m_m.meshScale(scale)));
        } else if (iequals(a.name, "Clockwise") && m_flipMesh) {
            auto b = parseBoolean(a.value);
            if (!b)
                problem(a.name, "\"" + a.value + "\" is not true or false");
            else
                set(i, *b ? "false" : "true");
        }
    }

    void inertia(size_t i)
    {
        const auto tokens = tokenize(m_e.attributes[i].value);
        double v[6];
        for (size_t k = 0; k < 6; ++k) {
            auto x = k < tokens.size() ? parseNumber(tokens[k]) : std::nullopt;
            if (!x) {
                problem("MOI", "expected 6 numbers");
                return;
            }
            v[k] = *x;
        }
        Eigen::Matrix3d I;
        I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
        const Eigen::Matrix3d m = m_m.inertia(I);
        const double out[6] = {m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(0, 2), m(1, 2)};
        set(i, numbers(out, 6));
    }

    // A Ball joint's Euler axis: three numbers in Body1's frame (Body2's for FixedEuler's third).
    void ballAxis(size_t i)
    {
        const XmlAttribute &a = m_e.attributes[i];
        const bool user = value("AxisMode") == "UserEuler";
        const std::string body = value(iequals(a.name, "Axis2") && !user ? "Body2ID" : "Body1ID");
        auto f = frameMap(a.name, body == "World" ? "" : body);
        auto v = f ? three(a.name, tokenize(a.value)) : std::nullopt;
        if (v)
            set(i, vectorText(mapVector(*f, *v, false)));
    }

    // Whether the driver's phase can be shifted by the offset (its time pattern repeats).
    bool checkDriver()
    {
        const double offset = shiftedPhase(0, m_in.options.phaseOffset);
        if (m_type == "Step" && offset != 0) {
            m_problem = "a Step driver's values are given at times, not over a repeating cycle, "
                        "so it has no phase to shift: mirror it with a phase offset of 0, or "
                        "write its mirror by hand";
            return false;
        }
        if (m_type == "StackedBoxCar" && offset != 0) {
            const auto cycles = tokenize(value("CycleTimes"));
            for (const auto &c : cycles)
                if (parseNumber(c) != parseNumber(cycles.front())) {
                    m_problem = "its box cars have different CycleTimes, so a phase offset "
                                "is not one shift in time: give them one cycle, or a phase "
                                "offset of 0";
                    return false;
                }
        }
        return true;
    }

    void driverPhase(size_t i)
    {
        const XmlAttribute &a = m_e.attributes[i];
        std::string out;
        for (const auto &token : tokenize(a.value)) {
            auto v = parseNumber(token);
            if (!v) {
                problem(a.name, "\"" + token + "\" is not a number");
                return;
            }
            out += (out.empty() ? "" : " ") + number(shiftedPhase(*v, m_in.options.phaseOffset));
        }
        set(i, out);
    }

    void attribute(size_t i)
    {
        const XmlAttribute &a = m_e.attributes[i];
        const AttributeDescription *d = findAttribute(*m_description, m_type, m_strap, a.name);
        if (!d)
            return; // not part of the schema (INTERFACE colours and the like): kept
        const std::string &kind = m_e.name;
        const std::string &name = a.name;
        // The attributes whose schema kind does not say how they mirror.
        if (kind == "BODY") {
            if (iequals(name, "Position"))
                return bodyPosition(i);
            if (iequals(name, "Quaternion"))
                return bodyOrientation(i);
            if (iequals(name, "LinearVelocity") || iequals(name, "AngularVelocity"))
                return bodyVelocity(i, iequals(name, "AngularVelocity"));
            if (iequals(name, "MOI"))
                return inertia(i);
            if (iequals(name, "GraphicFile") || iequals(name, "Scale") ||
                iequals(name, "Clockwise"))
                return mesh(i);
            if (iequals(name, "Offset")) { // in the body's own frame, which is mirrored
                if (auto v = three(name, tokenize(a.value)))
                    set(i, vectorText(m_m.point(*v)));
                return;
            }
            if (!partnerOf(name).empty())
                return bounds(i);
        }
        if (kind == "JOINT") {
            if (m_type == "Ball" && attributeNameMatches("Axis#", name))
                return ballAxis(i);
            // FixedEuler's middle axis is the cross product of the other two, which a mirror
            // turns the other way: its angle keeps its sign.
            if (m_type == "Ball" && value("AxisMode") == "FixedEuler" &&
                (iequals(name, "ParamLoStop1") || iequals(name, "ParamHiStop1")))
                return;
            if (iequals(name, "LoStopTorqueLimit") || iequals(name, "HiStopTorqueLimit"))
                return swappedNegated(i, false);
            if (iequals(name, "TargetVelocity")) // about the AMotor's axis
                if (auto v = parseNumber(a.value))
                    return set(i, number(-*v));
        }
        if (kind == "DRIVER" &&
            (iequals(name, "PhaseDelay") || iequals(name, "Delay") || iequals(name, "Delays")))
            return driverPhase(i);
        // Wrapping cylinders: the sense the path wraps in goes with the axis.
        const bool cylinder = kind == "MUSCLE" && (iequals(name, "CylinderAxis") ||
                                                   iequals(name, "CylinderQuaternion"));
        switch (d->kind) {
        case ValueKind::Identifier:
            return set(i, m_in.mirrored(trim(a.value)));
        case ValueKind::Reference:
            return reference(i, *d);
        case ValueKind::Point:
            return point(i);
        case ValueKind::Direction:
            return direction(i, cylinder);
        case ValueKind::Orientation:
            return orientation(i, cylinder);
        case ValueKind::Angle:
            if (!partnerOf(name).empty())
                return swappedNegated(i, true);
            if (auto v = negatedAngle(a.value))
                return set(i, *v);
            return problem(name, "\"" + a.value + "\" is not an angle");
        default:
            return; // numbers, choices, switches, lists, lengths: the same on both sides
        }
    }

    // The source's text with the new names and values, and the attributes added before the
    // start tag's end.
    std::string assemble() const
    {
        const std::int64_t base = m_e.range.begin;
        QString out = m_in.utf16.mid(qsizetype(base), qsizetype(m_e.range.end - base));
        struct Change {
            std::int64_t begin, end;
            QString text;
        };
        std::vector<Change> changes;
        for (const auto &[i, v] : m_values) {
            const TextRange &r = m_e.attributes[i].valueRange;
            changes.push_back(
                {r.begin - base, r.end - base, QString::fromStdString(escapeXmlAttribute(v))});
        }
        for (const auto &[i, n] : m_names) {
            const TextRange &r = m_e.attributes[i].nameRange;
            changes.push_back({r.begin - base, r.end - base, QString::fromStdString(n)});
        }
        if (!m_appended.empty()) {
            std::int64_t at = m_e.startTag.end - base - 1; // before '>'
            if (at > 0 && out[qsizetype(at - 1)] == u'/')
                --at;
            QString added;
            for (const auto &[n, v] : m_appended)
                added += " " + QString::fromStdString(n) + "=\"" +
                         QString::fromStdString(escapeXmlAttribute(v)) + "\"";
            changes.push_back({at, at, added});
        }
        std::sort(changes.begin(), changes.end(),
                  [](const Change &a, const Change &b) { return a.begin > b.begin; });
        for (const Change &c : changes)
            out.replace(qsizetype(c.begin), qsizetype(c.end - c.begin), c.text);
        return out.toStdString();
    }

    const Input &m_in;
    const Mirror &m_m;
    const XmlElement &m_e;
    const ElementDescription *m_description;
    std::string m_id, m_type, m_strap;
    bool m_old;
    std::map<size_t, std::string> m_values, m_names;
    std::vector<std::pair<std::string, std::string>> m_appended;
    std::set<size_t> m_done;
    std::string m_problem;
    bool m_flipMesh = false;
    std::string m_mirroredMesh;
};

// The line's indentation before an element, when only white space precedes it there.
std::string indentationBefore(const QString &text, std::int64_t begin)
{
    qsizetype start = qsizetype(begin);
    while (start > 0 && (text[start - 1] == u' ' || text[start - 1] == u'\t'))
        --start;
    if (start > 0 && text[start - 1] != u'\n')
        return {};
    return text.mid(start, qsizetype(begin) - start).toStdString();
}

std::string firstErrors(const DiagnosticList &diagnostics)
{
    std::string s;
    int n = 0;
    for (const auto &d : diagnostics.items())
        if (d.severity == Severity::Error && n++ < 3)
            s += (s.empty() ? "" : "; ") + d.format();
    return s;
}

// IOCONTROL's SanityCheckLeft, Right and Axis, written into the first IOCONTROL (replacing
// any of them it has without SanityCheckLeft) or a new one where the manual's order puts it.
std::vector<TextReplacement> ioControlEdits(const Input &in)
{
    const std::vector<std::pair<std::string, std::string>> wanted = {
        {"SanityCheckLeft", in.options.left},
        {"SanityCheckRight", in.options.right},
        {"SanityCheckAxis", std::string(1, in.mirror.axisName())}};
    for (const auto &e : in.doc.elements) {
        if (e.name != "IOCONTROL")
            continue;
        std::vector<TextReplacement> edits;
        std::string added;
        for (const auto &pair : wanted) {
            const std::string &name = pair.first, &v = pair.second;
            auto a = std::find_if(e.attributes.begin(), e.attributes.end(),
                                  [&](const XmlAttribute &x) { return iequals(x.name, name); });
            if (a != e.attributes.end())
                edits.push_back({a->valueRange, escapeXmlAttribute(v)});
            else
                added += " " + name + "=\"" + escapeXmlAttribute(v) + "\"";
        }
        const std::int64_t at = e.startTag.begin + std::int64_t(std::string("<IOCONTROL").size());
        if (!added.empty())
            edits.push_back({{at, at}, added});
        return edits;
    }
    std::string element = "<IOCONTROL";
    for (const auto &[name, v] : wanted)
        element += " " + name + "=\"" + escapeXmlAttribute(v) + "\"";
    element += "/>";
    const Insertion where = insertionPoint(in.doc, in.text, "IOCONTROL", {});
    return {{{where.position, where.position}, "\n" + where.indentation + element}};
}

} // namespace

MirrorOptions mirrorOptionsOf(const ModelDescription &model, MirrorOptions base)
{
    if (hasMirrorStrings(model)) {
        base.left = model.sanityCheckLeft;
        base.right = model.sanityCheckRight;
        base.axis = Mirror::fromAxisName(model.sanityCheckAxis).value_or(Mirror(1)).axis();
    } else {
        base.left = "Left";
        base.right = "Right";
        base.axis = 1;
    }
    return base;
}

bool hasMirrorStrings(const ModelDescription &model)
{
    return !model.sanityCheckLeft.empty() && !model.sanityCheckRight.empty();
}

bool isMirrorable(const std::string &kind)
{
    return kind == "BODY" || kind == "MARKER" || kind == "JOINT" || kind == "GEOM" ||
           kind == "MUSCLE" || kind == "DRIVER";
}

std::vector<size_t> leftElements(const XmlDocument &doc, const MirrorOptions &options)
{
    std::vector<size_t> found;
    if (options.left.empty())
        return found;
    for (size_t i = 0; i < doc.elements.size(); ++i) {
        const XmlElement &e = doc.elements[i];
        if (!isMirrorable(e.name) || (e.name == "DRIVER" && !options.drivers))
            continue;
        if (elementIdOf(e).find(options.left) != std::string::npos)
            found.push_back(i);
    }
    return found;
}

size_t MirrorPlan::replaced() const
{
    return size_t(std::count_if(elements.begin(), elements.end(), [](const MirroredElement &e) {
        return e.counterpart.has_value();
    }));
}

std::optional<std::string> mirroredElementText(const std::string &text,
                                               const ModelDescription &model, size_t element,
                                               const MirrorOptions &options,
                                               const std::vector<size_t> &mirroredSources,
                                               std::string &problem)
{
    Input in(text, model, options);
    if (element >= in.doc.elements.size()) {
        problem = "no such element";
        return std::nullopt;
    }
    for (size_t s : mirroredSources)
        if (s < in.doc.elements.size())
            in.sources.insert({in.doc.elements[s].name, elementIdOf(in.doc.elements[s])});
    return ElementMirror(in, element).run(problem);
}

MirrorPlan planMirror(const std::string &text, const ModelDescription &model,
                      const std::vector<size_t> &sources, const MirrorOptions &options)
{
    MirrorPlan plan;
    if (options.left.empty() || options.right.empty() || options.left == options.right) {
        plan.problem = "the Left and Right strings must be two different, non-empty strings";
        return plan;
    }
    if (model.diagnostics.hasErrors()) {
        plan.problem =
            "the model has errors; correct them first (" + firstErrors(model.diagnostics) + ")";
        return plan;
    }
    Input in(text, model, options);
    const XmlDocument &doc = in.doc;

    // The sources, and the elements left alone.
    std::vector<size_t> chosen;
    for (size_t index : sources) {
        if (index >= doc.elements.size() ||
            std::find(chosen.begin(), chosen.end(), index) != chosen.end())
            continue;
        const XmlElement &e = doc.elements[index];
        const std::string id = elementIdOf(e);
        const std::string name = e.name + " " + id;
        if (!isMirrorable(e.name))
            plan.skipped.push_back(name + ": only BODY, MARKER, JOINT, GEOM, MUSCLE and DRIVER "
                                          "elements are mirrored");
        else if (e.name == "DRIVER" && !options.drivers)
            plan.skipped.push_back(name + ": drivers are mirrored only when asked");
        else if (in.mirrored(id) == id)
            plan.skipped.push_back(name + ": its ID contains neither \"" + options.left +
                                   "\" nor \"" + options.right + "\"");
        else
            chosen.push_back(index);
    }
    std::sort(chosen.begin(), chosen.end());
    for (size_t index : chosen)
        in.sources.insert({doc.elements[index].name, elementIdOf(doc.elements[index])});
    if (chosen.empty()) {
        plan.problem = "there is nothing to mirror";
        return plan;
    }

    // Each mirror, the counterpart it replaces and its text.
    std::set<Key> targets;
    for (size_t index : chosen) {
        const XmlElement &e = doc.elements[index];
        MirroredElement m;
        m.source = index;
        m.kind = e.name;
        m.sourceId = elementIdOf(e);
        m.id = in.mirrored(m.sourceId);
        if (in.sources.count({m.kind, m.id})) {
            plan.problem = m.kind + " " + m.sourceId + " and its mirror " + m.id +
                           " are both to be mirrored: choose one side";
            return plan;
        }
        if (!targets.insert({m.kind, m.id}).second) {
            plan.problem = "two elements would both be mirrored as " + m.kind + " " + m.id;
            return plan;
        }
        if (auto it = in.firstOf.find({m.kind, m.id}); it != in.firstOf.end())
            m.counterpart = it->second;
        if (const std::string why = idProblem(doc, m.kind, m.id, m.counterpart); !why.empty()) {
            plan.problem =
                m.kind + " " + m.sourceId + " cannot be mirrored as " + m.id + ": " + why;
            return plan;
        }
        std::string why;
        auto mirrored = ElementMirror(in, index).run(why);
        if (!mirrored) {
            plan.problem = why;
            return plan;
        }
        m.text = *mirrored;
        plan.elements.push_back(std::move(m));
    }

    // Where each new mirror goes: after its source and after everything it names (a mirror
    // made in this command counts where it is inserted), so references still point earlier.
    const std::vector<IdReference> references = findReferences(doc, text);
    std::map<Key, std::int64_t> placed; // the mirrors' IDs and where they end up
    for (const auto &m : plan.elements)
        if (m.counterpart)
            placed[{m.kind, m.id}] = doc.elements[*m.counterpart].range.end;
    std::map<std::int64_t, std::string> insertions;
    for (const auto &m : plan.elements) {
        if (m.counterpart) {
            plan.edits.push_back({doc.elements[*m.counterpart].range, m.text});
            continue;
        }
        std::int64_t at = doc.elements[m.source].range.end;
        for (const IdReference &r : references) {
            if (r.element != m.source)
                continue;
            const std::string named = in.mirrored(r.id);
            for (const auto &kind : r.kinds) {
                if (auto p = placed.find({kind, named}); p != placed.end()) {
                    at = std::max(at, p->second);
                    break;
                }
                if (auto e = in.firstOf.find({kind, named}); e != in.firstOf.end()) {
                    at = std::max(at, doc.elements[e->second].range.end);
                    break;
                }
            }
        }
        if (oldStyleAt(in, at) != oldStyleAt(in, doc.elements[m.source].range.begin) &&
            m.kind != "BODY" && m.kind != "MARKER" && m.kind != "DRIVER") {
            plan.problem = m.kind + " " + m.id + " would go where IOCONTROL OldStyleInputs " +
                           "reads its numbers differently from " + m.sourceId + "'s";
            return plan;
        }
        placed[{m.kind, m.id}] = at;
        insertions[at] +=
            "\n" + indentationBefore(in.utf16, doc.elements[m.source].range.begin) + m.text;
    }
    for (const auto &[at, inserted] : insertions)
        plan.edits.push_back({{at, at}, inserted});
    if (!hasMirrorStrings(model))
        for (auto &edit : ioControlEdits(in))
            plan.edits.push_back(std::move(edit));
    std::sort(plan.edits.begin(), plan.edits.end(),
              [](const TextReplacement &a, const TextReplacement &b) {
                  return a.range.begin < b.range.begin;
              });

    // The result must load as the original did.
    plan.text = replacedText(text, plan.edits);
    ParseOptions parse;
    parse.graphicsRoot = options.graphicsRoot;
    const ModelDescription result = parseModelText(plan.text, model.fileName, parse);
    if (result.diagnostics.hasErrors()) {
        plan.problem = "the mirrored model would not load: " + firstErrors(result.diagnostics);
        plan.edits.clear();
        plan.text.clear();
    }
    return plan;
}

std::string replacedText(const std::string &text, std::vector<TextReplacement> replacements)
{
    QString out = QString::fromUtf8(text.data(), qsizetype(text.size()));
    std::stable_sort(replacements.begin(), replacements.end(),
                     [](const TextReplacement &a, const TextReplacement &b) {
                         return a.range.begin > b.range.begin;
                     });
    for (const auto &r : replacements)
        out.replace(qsizetype(r.range.begin), qsizetype(r.range.end - r.range.begin),
                    QString::fromStdString(r.text));
    return out.toStdString();
}

} // namespace gaitsym
