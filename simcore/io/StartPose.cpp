// SPDX-License-Identifier: GPL-3.0-or-later
// StartPose: the text edits that make a pose the model's start. A value written in a frame F
// for an element riding with body O (a joint's anchor with its Body1, a muscle's origin with
// its body) reads, after the pose, F1⁻¹ M_O F0 v: the pose's motion M_O of O applied to where
// the value was at the start (F0 v), seen from F where the pose put it (F1 = M_F F0). Values
// whose frame moved with their body are left as they are, byte for byte.
#include "StartPose.h"

#include "ModelStateAttributes.h"
#include "config/AttributeSchema.h"
#include "config/MirrorElements.h"
#include "config/StringGrammar.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

namespace gaitsym {

namespace {

// The shortest text that reads back as the same number; "0" for either zero.
std::string number(double value)
{
    if (value == 0)
        return "0";
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string threeNumbers(const Eigen::Vector3d &v)
{
    return number(v.x()) + " " + number(v.y()) + " " + number(v.z());
}

bool isName(const std::string &token)
{
    return !token.empty() && std::isalpha(static_cast<unsigned char>(token[0])) &&
           !parseNumber(token, true);
}

const XmlAttribute *findAttribute(const XmlElement &e, const std::string &name)
{
    for (const auto &a : e.attributes)
        if (iequals(a.name, name))
            return &a;
    return nullptr;
}

std::string valueOf(const XmlElement &e, const std::string &name)
{
    const XmlAttribute *a = findAttribute(e, name);
    return a ? trim(a->value) : std::string();
}

// OldStyleInputs in force at each element (GaitSym 2014's default: true).
std::vector<bool> oldStyleByElement(const XmlDocument &doc)
{
    std::vector<bool> old;
    bool now = true;
    for (const auto &e : doc.elements) {
        old.push_back(now);
        if (e.name == "IOCONTROL")
            if (auto v = parseBoolean(valueOf(e, "OldStyleInputs")))
                now = *v;
    }
    return old;
}

// One element's changed and added attributes.
class ElementEdits {
public:
    explicit ElementEdits(const XmlElement &e) : m_e(e) {}

    void set(const std::string &name, const std::string &value)
    {
        if (const XmlAttribute *a = findAttribute(m_e, name))
            m_replaced[a->valueRange.begin] = {a->valueRange, escapeXmlAttribute(value)};
        else
            m_added += " " + name + "=\"" + escapeXmlAttribute(value) + "\"";
    }
    bool empty() const { return m_replaced.empty() && m_added.empty(); }
    void appendTo(std::vector<TextReplacement> &edits) const
    {
        for (const auto &[begin, r] : m_replaced)
            edits.push_back(r);
        if (!m_added.empty()) {
            // After the last attribute's closing quote.
            std::int64_t at = -1;
            for (const auto &a : m_e.attributes)
                at = std::max(at, a.valueRange.end + 1);
            edits.push_back({{at, at}, m_added});
        }
    }

private:
    const XmlElement &m_e;
    std::map<std::int64_t, TextReplacement> m_replaced;
    std::string m_added;
};

class Writer {
public:
    Writer(const std::string &text, const PoseModel &pose, const std::vector<double> &values)
        : m_text(text), m_pose(pose), m_model(pose.model()), m_values(values),
          m_motion(pose.displacements(values)), m_old(oldStyleByElement(m_model.document))
    {
    }

    StartPoseEdits run()
    {
        StartPoseEdits result;
        const XmlDocument &doc = m_model.document;
        for (size_t i = 0; i < doc.elements.size() && m_problem.empty(); ++i) {
            const XmlElement &e = doc.elements[i];
            ElementEdits edits(e);
            if (e.name == "BODY")
                body(e, edits);
            else if (e.name == "JOINT" || e.name == "GEOM" || e.name == "MUSCLE" ||
                     e.name == "MARKER" || e.name == "REPORTER")
                attached(e, m_old[i], edits);
            if (e.name == "JOINT")
                reference(e, edits);
            if (!edits.empty()) {
                edits.appendTo(result.edits);
                result.changed.push_back(e.name + " " + elementIdOf(e));
            }
        }
        if (!m_problem.empty()) {
            result.problem = m_problem;
            result.edits.clear();
            result.changed.clear();
            return result;
        }
        std::sort(result.edits.begin(), result.edits.end(),
                  [](const auto &a, const auto &b) { return a.range.begin < b.range.begin; });
        result.text = replacedText(m_text, result.edits);
        return result;
    }

private:
    const Displacement &motionOf(const std::string &body) const
    {
        static const Displacement none;
        auto it = m_motion.find(body);
        return it == m_motion.end() ? none : it->second;
    }
    bool moved(const std::string &body) const { return !motionOf(body).identity; }

    BodyPose startOf(const std::string &body) const
    {
        if (const BodyDescription *b = m_model.findBody(body))
            return {b->position, b->orientation};
        return {};
    }

    // A BODY: moved, or placed relative to a body or marker that moved, it is written where the
    // pose puts it, in world coordinates, as the model-state writer writes it.
    void body(const XmlElement &e, ElementEdits &edits)
    {
        const BodyDescription *b = m_model.findBody(elementIdOf(e));
        if (!b)
            return;
        bool rewrite = moved(b->id);
        for (const char *name : {"Position", "Quaternion"}) {
            const auto tokens = tokenize(valueOf(e, name));
            if (tokens.empty() || !isName(tokens[0]) || tokens[0] == "World")
                continue;
            std::string frame = tokens[0];
            for (const auto &m : m_model.markers)
                if (m.id == frame)
                    frame = m.bodyID;
            rewrite = rewrite || moved(frame);
        }
        if (!rewrite)
            return;
        if (b->density > 0)
            for (const auto &[name, value] : explicitMassAttributes(*b, number))
                edits.set(name, value);
        const BodyPose posed = motionOf(b->id).pose({b->position, b->orientation});
        edits.set("Position", worldPositionText(posed.position, number));
        edits.set("Quaternion", worldQuaternionText(posed.orientation, number));
    }

    // The body a value of the element rides with ("" for the world), and the frame its bare
    // numbers are in, as the parser reads them.
    void ownerAndBare(const XmlElement &e, const std::string &name, bool old, std::string &owner,
                      std::string &bare) const
    {
        auto world = [](const std::string &id) { return id == "World" ? std::string() : id; };
        if (e.name == "JOINT") {
            const std::string type = valueOf(e, "Type");
            const std::string body1 = world(valueOf(e, "Body1ID"));
            const std::string body2 = world(valueOf(e, "Body2ID"));
            const bool second = iequals(name, "Body2HingeAnchor") ||
                                iequals(name, "Body2BallAnchor") || iequals(name, "Body2HingeAxis");
            owner = second || iequals(name, "UniversalAxis2") ? body2 : body1;
            bare = second ? body2 : (old && type != "AMotor" ? body1 : std::string());
            return;
        }
        if (e.name == "GEOM" || e.name == "MARKER" || e.name == "REPORTER") {
            owner = world(valueOf(e, "BodyID"));
            bare = e.name == "GEOM" && old ? owner : std::string();
            return;
        }
        // MUSCLE
        if (iequals(name, "Origin") || iequals(name, "Insertion") || iequals(name, "MidPoint"))
            owner = world(valueOf(e, name + "BodyID"));
        else if (attributeNameMatches("ViaPoint#", name)) {
            const std::string n = name.substr(8);
            owner = world(findAttribute(e, "ViaPointBody" + n) ? valueOf(e, "ViaPointBody" + n)
                                                               : valueOf(e, name + "BodyID"));
        } else
            owner = world(valueOf(e, "CylinderBodyID"));
        bare = old ? owner : std::string();
    }

    // Every point, direction and orientation of an element attached to bodies.
    void attached(const XmlElement &e, bool old, ElementEdits &edits)
    {
        const ElementDescription *d = findElementDescription(e.name);
        if (!d)
            return;
        const std::string type = valueOf(e, "Type"), strap = valueOf(e, "Strap");
        for (const XmlAttribute &a : e.attributes) {
            const AttributeDescription *ad = gaitsym::findAttribute(*d, type, strap, a.name);
            if (!ad || (ad->kind != ValueKind::Point && ad->kind != ValueKind::Direction &&
                        ad->kind != ValueKind::Orientation))
                continue;
            // A swing-clearance reporter's direction is the world's, whatever its body does.
            if (e.name == "REPORTER" && iequals(a.name, "DirectionAxis"))
                continue;
            std::string owner, bare;
            ownerAndBare(e, a.name, old, owner, bare);
            auto tokens = tokenize(a.value);
            bool prefixed = false;
            std::string frame = bare;
            if (!tokens.empty() && isName(tokens[0])) {
                prefixed = true;
                frame = tokens[0] == "World" ? std::string() : tokens[0];
                tokens.erase(tokens.begin());
            }
            if (frame == owner || (!moved(frame) && !moved(owner)))
                continue;
            // The frame's motion undone after the owner's: identity when they moved together.
            const Displacement relative = motionOf(frame).inverse().after(motionOf(owner));
            const BodyPose f0 = startOf(frame);
            auto mapPoint = [&](const Eigen::Vector3d &v) -> Eigen::Vector3d {
                const Eigen::Vector3d world = f0.position + f0.orientation * v;
                return f0.orientation.conjugate() * (relative.point(world) - f0.position);
            };
            auto mapDirection = [&](const Eigen::Vector3d &v) -> Eigen::Vector3d {
                return f0.orientation.conjugate() * relative.direction(f0.orientation * v);
            };
            std::optional<std::string> text;
            if (ad->kind == ValueKind::Orientation)
                text = orientation(a.name, tokens, f0, relative);
            else if (ad->kind == ValueKind::Point)
                text = vector(a.name, tokens, mapPoint);
            else
                text = vector(a.name, tokens, mapDirection);
            if (!text)
                return;
            if (!text->empty())
                edits.set(a.name,
                          (prefixed ? (frame.empty() ? "World" : frame) + " " : "") + *text);
        }
    }

    // The three numbers mapped; empty when they come out the same, nothing on a problem.
    template <typename Map>
    std::optional<std::string> vector(const std::string &name,
                                      const std::vector<std::string> &tokens, Map map)
    {
        Eigen::Vector3d v;
        for (int k = 0; k < 3; ++k) {
            auto x = tokens.size() == 3 ? parseNumber(tokens[size_t(k)]) : std::nullopt;
            if (!x) {
                m_problem = name + ": expected three numbers";
                return std::nullopt;
            }
            v[k] = *x;
        }
        const Eigen::Vector3d w = map(v);
        if ((w - v).norm() <= 1e-12 * (1 + v.norm()))
            return std::string();
        return threeNumbers(w);
    }

    std::optional<std::string> orientation(const std::string &name,
                                           const std::vector<std::string> &tokens,
                                           const BodyPose &f0, const Displacement &relative)
    {
        std::string why;
        auto q = tokens.size() == 4 ? parseQuaternionTokens(tokens, why) : std::nullopt;
        if (!q) {
            m_problem = name + ": " + (why.empty() ? "expected four numbers" : why);
            return std::nullopt;
        }
        const Eigen::Quaterniond r =
            (f0.orientation.conjugate() * relative.orientation(f0.orientation * *q)).normalized();
        if (r.angularDistance(*q) <= 1e-12)
            return std::string();
        // An angle and an axis stay so, in the unit they were written in.
        const char unit = tokens[0].back();
        if (unit == 'd' || unit == 'D' || unit == 'r' || unit == 'R') {
            Eigen::Quaterniond p = r;
            if (p.w() < 0)
                p.coeffs() *= -1;
            const Eigen::AngleAxisd aa(p);
            const Eigen::Vector3d axis = aa.angle() == 0 ? Eigen::Vector3d::UnitX() : aa.axis();
            const bool degrees = unit == 'd' || unit == 'D';
            return number(degrees ? aa.angle() * 180 / M_PI : aa.angle()) + unit + " " +
                   threeNumbers(axis);
        }
        return number(r.w()) + " " + number(r.x()) + " " + number(r.y()) + " " + number(r.z());
    }

    // A posed hinge's StartAngleReference and slider's StartDistanceReference.
    void reference(const XmlElement &e, ElementEdits &edits)
    {
        const std::string id = elementIdOf(e);
        const auto &coordinates = m_pose.coordinates();
        for (size_t k = 0; k < coordinates.size(); ++k) {
            const PoseCoordinate &c = coordinates[k];
            if (c.jointID != id || (c.type != JointType::Hinge && c.type != JointType::Slider))
                continue;
            const double v = std::clamp(k < m_values.size() ? m_values[k] : c.start, c.lo, c.hi);
            if (v == c.start)
                continue;
            const std::string name =
                c.type == JointType::Hinge ? "StartAngleReference" : "StartDistanceReference";
            const std::string was = valueOf(e, name);
            const bool degrees = c.type == JointType::Hinge && !was.empty() &&
                                 (was.back() == 'd' || was.back() == 'D');
            edits.set(name, degrees ? number(v * 180 / M_PI) + "d" : number(v));
        }
    }

    const std::string &m_text;
    const PoseModel &m_pose;
    const ModelDescription &m_model;
    const std::vector<double> &m_values;
    std::map<std::string, Displacement> m_motion;
    std::vector<bool> m_old;
    std::string m_problem;
};

} // namespace

StartPoseEdits startPoseEdits(const std::string &text, const PoseModel &pose,
                              const std::vector<double> &values)
{
    return Writer(text, pose, values).run();
}

} // namespace gaitsym
