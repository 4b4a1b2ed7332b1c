// SPDX-License-Identifier: GPL-3.0-or-later
// ParseContext: ID registry and the position/orientation string grammar of the manual.
#include "ParseContext.h"

#include "StringGrammar.h"

#include <cctype>
#include <cmath>

namespace gaitsym {

ParseContext::ParseContext(ModelDescription &m, const ParseOptions &o)
    : model(m), diagnostics(m.diagnostics), options(o), oldStyleInputs(!o.newStyleInputs)
{
}

void ParseContext::prescan(const XmlDocument &document)
{
    for (const auto &element : document.elements) {
        for (const auto &a : element.attributes) {
            if (iequals(a.name, "ID")) {
                m_all[element.name].emplace(trim(a.value), element.location);
                break;
            }
        }
    }
}

bool ParseContext::registerId(ElementReader &reader, const std::string &space)
{
    auto idText = reader.text("ID", Need::Required);
    if (!idText)
        return false;
    const std::string id = trim(*idText);
    if (id.empty()) {
        reader.error("ID", "the ID is empty: expected a name");
        return false;
    }
    if (tokenize(id).size() != 1) {
        reader.error("ID", "the ID \"" + id + "\" contains white space: expected a single name");
        return false;
    }
    if (!std::isalpha(static_cast<unsigned char>(id[0])))
        reader.warning("ID", "the ID \"" + id +
                                 "\" does not start with a letter, so position strings cannot "
                                 "refer to it");
    auto &seen = m_seen[space];
    if (auto it = seen.find(id); it != seen.end()) {
        reader.error("ID", "duplicate " + space + " ID \"" + id + "\": already used at line " +
                               std::to_string(it->second.line) +
                               "; IDs must be unique within an element type");
        return false;
    }
    for (const auto &[otherSpace, ids] : m_seen) {
        if (otherSpace == space)
            continue;
        if (auto it = ids.find(id); it != ids.end())
            reader.warning("ID", "the ID \"" + id + "\" is also used by a " + otherSpace +
                                     " at line " + std::to_string(it->second.line) +
                                     "; dump files and look-ups take the first of BODY, JOINT, "
                                     "GEOM, MUSCLE, DRIVER, DATATARGET, REPORTER");
    }
    seen.emplace(id, reader.location());
    return true;
}

bool ParseContext::bodyFrame(const std::string &id, Frame &frame) const
{
    auto it = m_bodies.find(id);
    if (it == m_bodies.end())
        return false;
    frame = it->second;
    return true;
}

const MarkerDescription *ParseContext::findMarker(const std::string &id) const
{
    for (const auto &m : model.markers)
        if (m.id == id)
            return &m;
    return nullptr;
}

bool ParseContext::lookupBody(ElementReader &reader, const std::string &attribute,
                              const std::string &name, bool allowWorld, Frame &frame,
                              std::string *bodyID)
{
    if (bodyFrame(name, frame)) {
        if (bodyID)
            *bodyID = name;
        return true;
    }
    if (name == "World") {
        if (allowWorld) {
            frame = Frame();
            if (bodyID)
                bodyID->clear();
            return true;
        }
        reader.error(attribute, "\"World\" is not allowed here: expected the ID of a BODY");
        return false;
    }
    auto later = m_all.find("BODY");
    if (later != m_all.end()) {
        if (auto it = later->second.find(name); it != later->second.end()) {
            reader.error(attribute, "BODY \"" + name + "\" is defined later, at line " +
                                        std::to_string(it->second.line) +
                                        ": references must point to elements earlier in the "
                                        "file");
            return false;
        }
    }
    reader.error(attribute, "unknown BODY ID \"" + name + "\"" +
                                (allowWorld ? ": expected the ID of an earlier BODY or World"
                                            : ": expected the ID of an earlier BODY"));
    return false;
}

bool ParseContext::splitReference(ElementReader &reader, const std::string &attribute,
                                  const std::vector<std::string> &tokens, const Frame &bareFrame,
                                  Frame &frame, size_t &firstNumber)
{
    if (!tokens.empty() && std::isalpha(static_cast<unsigned char>(tokens[0][0])) &&
        !parseNumber(tokens[0], true)) {
        firstNumber = 1;
        return lookupBody(reader, attribute, tokens[0], true, frame);
    }
    frame = bareFrame;
    firstNumber = 0;
    return true;
}

std::optional<Eigen::Vector3d> ParseContext::threeNumbers(ElementReader &reader,
                                                          const std::string &attribute,
                                                          const std::vector<std::string> &tokens,
                                                          size_t first)
{
    const size_t available = tokens.size() - first;
    if (available < 3) {
        reader.error(attribute, "expected 3 numbers" +
                                    std::string(first ? " after the body ID" : "") + ", found " +
                                    std::to_string(available));
        return std::nullopt;
    }
    double v[3];
    for (size_t i = 0; i < 3; ++i) {
        auto x = parseNumber(tokens[first + i]);
        if (!x) {
            reader.error(attribute,
                         "expected a finite number, found \"" + tokens[first + i] + "\"");
            return std::nullopt;
        }
        v[i] = *x;
    }
    if (available > 3)
        reader.warning(attribute, "expected 3 numbers, found " + std::to_string(available) +
                                      "; the extra values are ignored");
    return Eigen::Vector3d(v[0], v[1], v[2]);
}

bool ParseContext::referencedTokens(ElementReader &reader, const std::string &attribute,
                                    Need need, const Frame &bareFrame,
                                    std::vector<std::string> &tokens, Frame &frame, size_t &first)
{
    auto text = reader.text(attribute, need);
    if (!text)
        return false;
    tokens = tokenize(*text);
    first = 0;
    return splitReference(reader, attribute, tokens, bareFrame, frame, first);
}

std::optional<Eigen::Vector3d> ParseContext::referencedVector(ElementReader &reader,
                                                              const std::string &attribute,
                                                              Need need, const Frame &bareFrame,
                                                              Frame &frame)
{
    std::vector<std::string> tokens;
    size_t first = 0;
    if (!referencedTokens(reader, attribute, need, bareFrame, tokens, frame, first))
        return std::nullopt;
    return threeNumbers(reader, attribute, tokens, first);
}

std::optional<Eigen::Vector3d> ParseContext::point(ElementReader &reader,
                                                   const std::string &attribute, Need need,
                                                   const Frame &bareFrame)
{
    Frame frame;
    auto p = referencedVector(reader, attribute, need, bareFrame, frame);
    if (!p)
        return std::nullopt;
    return frame.pointToWorld(*p);
}

std::optional<Eigen::Vector3d> ParseContext::direction(ElementReader &reader,
                                                       const std::string &attribute, Need need,
                                                       const Frame &bareFrame)
{
    Frame frame;
    auto v = referencedVector(reader, attribute, need, bareFrame, frame);
    if (!v)
        return std::nullopt;
    if (v->stableNorm() < 1e-12) {
        reader.error(attribute, "the axis has zero length: expected a direction");
        return std::nullopt;
    }
    // Stably: the plain norm of (0 1 1e308) overflows and would leave a zero axis.
    return (frame.orientation * unitVector(*v)).normalized();
}

std::optional<Eigen::Quaterniond> ParseContext::orientation(ElementReader &reader,
                                                            const std::string &attribute,
                                                            Need need, const Frame &bareFrame)
{
    std::vector<std::string> tokens;
    Frame frame;
    size_t first = 0;
    if (!referencedTokens(reader, attribute, need, bareFrame, tokens, frame, first))
        return std::nullopt;
    std::vector<std::string> rest(tokens.begin() + long(first), tokens.end());
    std::string problem;
    auto q = parseQuaternionTokens(rest, problem);
    if (!q) {
        reader.error(attribute, problem);
        return std::nullopt;
    }
    if (rest.size() > 4)
        reader.warning(attribute, "expected 4 numbers, found " + std::to_string(rest.size()) +
                                      "; the extra values are ignored");
    return (frame.orientation * *q).normalized();
}

void ParseContext::compatibilityWarning(ElementReader &reader, const std::string &attribute,
                                        const std::string &what, const std::string &section)
{
    reader.warning(attribute, what + " (a deliberate difference from GaitSym 2014: see "
                                     "docs/compatibility.md, section \"" +
                                  section + "\")");
}

ParseContext::ErpCfm ParseContext::erpCfm(ElementReader &reader, const std::string &erpName,
                                          const std::string &cfmName,
                                          const std::string &springName,
                                          const std::string &dampingName)
{
    ErpCfm result;
    auto spring = reader.number(springName, Need::Optional);
    if (!spring) {
        if (reader.has(dampingName)) {
            reader.error(dampingName, dampingName + " needs " + springName + " beside it");
            return result;
        }
        result.erp = reader.number(erpName, Need::Optional);
        result.cfm = reader.number(cfmName, Need::Optional);
        return result;
    }
    if (*spring <= 0) {
        reader.error(springName,
                     "expected a spring constant greater than zero, found " + formatNumber(*spring));
        return result;
    }
    // Spring and damping: ERP = h ks / (h ks + kd), CFM = 1 / (h ks + kd). Spring and ERP:
    // CFM = ERP / (h ks).
    std::optional<double> damping = reader.number(dampingName, Need::Optional), erp;
    if (damping) {
        if (*damping < 0) {
            reader.error(dampingName, "expected a damping constant of zero or more, found " +
                                          formatNumber(*damping));
            return result;
        }
        for (const std::string &ignored : {erpName, cfmName})
            if (reader.has(ignored))
                reader.warning(ignored, "ignored: " + springName + " and " + dampingName +
                                            " set ERP and CFM");
    } else {
        erp = reader.number(erpName, Need::Optional);
        if (!erp) {
            reader.error(springName,
                         springName + " needs " + dampingName + " or " + erpName + " beside it");
            return result;
        }
        if (reader.has(cfmName))
            reader.warning(cfmName, "ignored: " + springName + " and " + erpName + " set CFM");
    }
    auto convert = [&](double h) {
        ErpCfm c;
        if (damping) {
            c.erp = h * *spring / (h * *spring + *damping);
            c.cfm = 1.0 / (h * *spring + *damping);
        } else {
            c.erp = *erp;
            c.cfm = *erp / (h * *spring);
        }
        return c;
    };
    result = convert(conversionStepSize);
    if (conversionStepSize == integrationStepSize)
        return result;
    // Before GLOBAL, GaitSym 2014 converted with a step of 0. Where that gives an infinite or
    // undefined ERP or CFM (no damping beside the spring), GaitSym 2014 could not run the model,
    // and the manual's conversion with GLOBAL's step stands.
    if (std::isfinite(*result.erp) && std::isfinite(*result.cfm)) {
        if (!firstBeforeGlobalConversion)
            firstBeforeGlobalConversion =
                Cited{reader.where(springName), reader.name(), reader.id(), springName};
        return result;
    }
    reader.warning(springName, "GaitSym 2014 converted this element's spring constants with a "
                               "step size of 0 (the element comes before GLOBAL), which gives an "
                               "infinite constraint force mixing; they are converted with "
                               "GLOBAL's IntegrationStepSize instead");
    return convert(integrationStepSize);
}

const BodyDescription *ModelDescription::findBody(const std::string &id) const
{
    for (const auto &b : bodies)
        if (b.id == id)
            return &b;
    return nullptr;
}

} // namespace gaitsym
