// SPDX-License-Identifier: GPL-3.0-or-later
// ElementReader: attribute look-up and conversion with located diagnostics.
#include "ElementReader.h"

#include "StringGrammar.h"

#include <limits>

namespace gaitsym {

ElementReader::ElementReader(const XmlElement &element, DiagnosticList &diagnostics,
                             const ParseLimits &limits, AttributeObserver *observer)
    : m_element(element), m_diagnostics(diagnostics), m_limits(limits),
      m_used(element.attributes.size(), false), m_observer(observer)
{
    for (const auto &a : element.attributes)
        if (iequals(a.name, "ID")) {
            m_id = trim(a.value);
            break;
        }
    if (m_observer) {
        // The first match wins, as in find().
        for (auto it = element.attributes.rbegin(); it != element.attributes.rend(); ++it) {
            if (iequals(it->name, "Type"))
                m_type = trim(it->value);
            else if (iequals(it->name, "Strap"))
                m_strap = trim(it->value);
        }
    }
}

const XmlAttribute *ElementReader::find(const std::string &attribute)
{
    if (m_observer)
        m_observer->attributeAsked({m_element.name, m_id, m_type, m_strap, attribute});
    for (size_t i = 0; i < m_element.attributes.size(); ++i) {
        if (iequals(m_element.attributes[i].name, attribute)) {
            m_used[i] = true;
            return &m_element.attributes[i];
        }
    }
    return nullptr;
}

void ElementReader::acceptAll() { std::fill(m_used.begin(), m_used.end(), true); }

SourceLocation ElementReader::where(const std::string &attribute)
{
    for (const auto &a : m_element.attributes)
        if (iequals(a.name, attribute))
            return a.location;
    return m_element.location;
}

void ElementReader::error(const std::string &attribute, const std::string &message)
{
    m_diagnostics.error(where(attribute), m_element.name, m_id, attribute, message);
}

void ElementReader::warning(const std::string &attribute, const std::string &message)
{
    m_diagnostics.warning(where(attribute), m_element.name, m_id, attribute, message);
}

void ElementReader::missing(const std::string &attribute)
{
    m_diagnostics.error(m_element.location, m_element.name, m_id, attribute,
                        "required attribute " + attribute + " is missing");
}

std::optional<std::string> ElementReader::text(const std::string &attribute, Need need)
{
    const XmlAttribute *a = find(attribute);
    if (!a) {
        if (need == Need::Required)
            missing(attribute);
        return std::nullopt;
    }
    // A cheap upper bound on the number of values: the count of space-separated runs.
    if (std::int64_t(a->value.size()) / 2 >= m_limits.maxNumbersPerAttribute) {
        std::int64_t runs = 0;
        bool inRun = false;
        for (char c : a->value) {
            const bool space = c == ' ' || c == '\t' || c == '\n' || c == '\r';
            runs += !space && !inRun;
            inRun = !space;
        }
        if (runs > m_limits.maxNumbersPerAttribute) {
            error(attribute, "has " + std::to_string(runs) + " values, over the limit of " +
                                 std::to_string(m_limits.maxNumbersPerAttribute) +
                                 " (raise it with --max-numbers)");
            return std::nullopt;
        }
    }
    return a->value;
}

std::optional<double> ElementReader::number(const std::string &attribute, Need need,
                                            bool allowInfinity)
{
    auto t = text(attribute, need);
    if (!t)
        return std::nullopt;
    auto tokens = tokenize(*t);
    if (tokens.empty()) {
        error(attribute, "expected a number, found an empty value");
        return std::nullopt;
    }
    auto v = parseNumber(tokens[0], allowInfinity);
    if (!v) {
        error(attribute, "expected a finite number, found \"" + tokens[0] + "\"");
        return std::nullopt;
    }
    if (tokens.size() > 1)
        warning(attribute, "expected one number, found " + std::to_string(tokens.size()) +
                               "; the extra values are ignored");
    return v;
}

std::optional<double> ElementReader::positiveNumber(const std::string &attribute, Need need)
{
    auto v = number(attribute, need);
    if (v && *v <= 0) {
        error(attribute, "expected a number greater than zero, found " + formatNumber(*v));
        return std::nullopt;
    }
    return v;
}

std::optional<double> ElementReader::angle(const std::string &attribute, Need need)
{
    auto t = text(attribute, need);
    if (!t)
        return std::nullopt;
    auto tokens = tokenize(*t);
    if (tokens.empty()) {
        error(attribute, "expected an angle, found an empty value");
        return std::nullopt;
    }
    auto v = parseAngleToken(tokens[0]);
    if (!v) {
        error(attribute, "expected an angle (a number, optionally followed by d for degrees or "
                         "r for radians), found \"" +
                             tokens[0] + "\"");
        return std::nullopt;
    }
    if (tokens.size() > 1)
        warning(attribute, "expected one angle, found " + std::to_string(tokens.size()) +
                               " values; the extra values are ignored");
    return v;
}

std::optional<int> ElementReader::integer(const std::string &attribute, Need need)
{
    auto v = number(attribute, need);
    if (!v)
        return std::nullopt;
    // Outside int's range the conversion itself would be undefined, so it is tested first.
    constexpr double lowest = std::numeric_limits<int>::min(),
                     highest = std::numeric_limits<int>::max();
    if (!(*v >= lowest && *v <= highest)) {
        error(attribute, "expected a whole number from " + formatNumber(lowest) + " to " +
                             formatNumber(highest) + ", found " + formatNumber(*v));
        return std::nullopt;
    }
    if (*v != double(int(*v))) {
        error(attribute, "expected a whole number, found " + formatNumber(*v));
        return std::nullopt;
    }
    return int(*v);
}

std::optional<bool> ElementReader::boolean(const std::string &attribute, Need need)
{
    auto t = text(attribute, need);
    if (!t)
        return std::nullopt;
    auto v = parseBoolean(*t);
    if (!v)
        error(attribute, "expected a boolean (true, false, 1 or 0), found \"" + *t + "\"");
    return v;
}

std::optional<std::vector<double>> ElementReader::numbers(const std::string &attribute,
                                                          size_t count, Need need)
{
    auto t = text(attribute, need);
    if (!t)
        return std::nullopt;
    auto tokens = tokenize(*t);
    if (tokens.size() < count) {
        error(attribute, "expected " + std::to_string(count) + " numbers, found " +
                             std::to_string(tokens.size()));
        return std::nullopt;
    }
    std::vector<double> values;
    for (size_t i = 0; i < count; ++i) {
        auto v = parseNumber(tokens[i]);
        if (!v) {
            error(attribute, "expected a finite number, found \"" + tokens[i] + "\" (value " +
                                 std::to_string(i + 1) + " of " + std::to_string(count) + ")");
            return std::nullopt;
        }
        values.push_back(*v);
    }
    if (tokens.size() > count)
        warning(attribute, "expected " + std::to_string(count) + " numbers, found " +
                               std::to_string(tokens.size()) + "; the extra values are ignored");
    return values;
}

std::optional<Eigen::Vector3d> ElementReader::vector3(const std::string &attribute, Need need)
{
    auto v = numbers(attribute, 3, need);
    if (!v)
        return std::nullopt;
    return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<std::vector<double>> ElementReader::numberList(const std::string &attribute,
                                                             size_t minimum, Need need)
{
    auto t = text(attribute, need);
    if (!t)
        return std::nullopt;
    auto tokens = tokenize(*t);
    if (std::int64_t(tokens.size()) > m_limits.maxNumbersPerAttribute) {
        error(attribute, "has " + std::to_string(tokens.size()) + " numbers, over the limit of " +
                             std::to_string(m_limits.maxNumbersPerAttribute) +
                             " (raise it with --max-numbers)");
        return std::nullopt;
    }
    if (tokens.size() < minimum) {
        error(attribute, "expected at least " + std::to_string(minimum) + " numbers, found " +
                             std::to_string(tokens.size()));
        return std::nullopt;
    }
    std::vector<double> values;
    values.reserve(tokens.size());
    for (size_t i = 0; i < tokens.size(); ++i) {
        auto v = parseNumber(tokens[i]);
        if (!v) {
            error(attribute, "expected a finite number, found \"" + tokens[i] + "\" (value " +
                                 std::to_string(i + 1) + ")");
            return std::nullopt;
        }
        values.push_back(*v);
    }
    return values;
}

void ElementReader::reportUnused()
{
    for (size_t i = 0; i < m_element.attributes.size(); ++i)
        if (!m_used[i])
            m_diagnostics.warning(m_element.attributes[i].location, m_element.name, m_id,
                                  m_element.attributes[i].name,
                                  "unknown attribute for this element; ignored");
}

} // namespace gaitsym
