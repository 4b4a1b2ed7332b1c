// SPDX-License-Identifier: GPL-3.0-or-later
// ElementReader: typed, case-insensitive access to one element's attributes, reporting every
// problem as a located diagnostic and warning about attributes nobody asked for.
#pragma once

#include "Diagnostics.h"
#include "XmlReader.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

enum class Need { Optional, Required };

// One attribute a parser asked an element for (by find, has, accept or a getter), with the
// element's raw Type and Strap values (empty when it has none).
struct AttributeRequest {
    const std::string &element;
    const std::string &id;
    const std::string &type;
    const std::string &strap;
    const std::string &attribute;
};

// Told of every attribute request while a file is parsed (ParseOptions::attributeObserver);
// the attribute-schema test holds the parser against AttributeSchema with it.
class AttributeObserver {
public:
    virtual ~AttributeObserver() = default;
    virtual void attributeAsked(const AttributeRequest &request) = 0;
};

class ElementReader {
public:
    ElementReader(const XmlElement &element, DiagnosticList &diagnostics,
                  const ParseLimits &limits, AttributeObserver *observer = nullptr);

    const std::string &name() const { return m_element.name; }
    const std::string &id() const { return m_id; }
    const SourceLocation &location() const { return m_element.location; }

    // The attribute (case-insensitive, first match wins), marking it as used.
    const XmlAttribute *find(const std::string &attribute);
    bool has(const std::string &attribute) { return find(attribute) != nullptr; }
    // Marks attributes that are accepted without effect (written by GaitSym 2014 itself).
    void accept(const std::string &attribute) { find(attribute); }
    void acceptAll();

    std::optional<std::string> text(const std::string &attribute, Need need);
    std::optional<double> number(const std::string &attribute, Need need,
                                 bool allowInfinity = false);
    std::optional<double> positiveNumber(const std::string &attribute, Need need);
    std::optional<double> angle(const std::string &attribute, Need need);
    std::optional<int> integer(const std::string &attribute, Need need);
    std::optional<bool> boolean(const std::string &attribute, Need need);
    // Exactly `count` numbers (fewer is an error, more a warning).
    std::optional<std::vector<double>> numbers(const std::string &attribute, size_t count,
                                               Need need);
    std::optional<Eigen::Vector3d> vector3(const std::string &attribute, Need need);
    // Any number of numbers (at least `minimum`), within the numbers-per-attribute limit.
    std::optional<std::vector<double>> numberList(const std::string &attribute, size_t minimum,
                                                  Need need);

    void error(const std::string &attribute, const std::string &message);
    void warning(const std::string &attribute, const std::string &message);
    SourceLocation where(const std::string &attribute);

    // Warns about every attribute that no getter asked for.
    void reportUnused();

    DiagnosticList &diagnostics() { return m_diagnostics; }
    const ParseLimits &limits() const { return m_limits; }

private:
    void missing(const std::string &attribute);

    const XmlElement &m_element;
    DiagnosticList &m_diagnostics;
    const ParseLimits &m_limits;
    std::vector<bool> m_used;
    std::string m_id;
    AttributeObserver *m_observer;
    std::string m_type, m_strap; // read only for the observer
};

} // namespace gaitsym
