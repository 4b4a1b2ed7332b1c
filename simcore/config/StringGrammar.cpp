// SPDX-License-Identifier: GPL-3.0-or-later
// StringGrammar: strict parsing of numbers, angles, booleans and quaternion strings.
#include "StringGrammar.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace gaitsym {

std::vector<std::string> tokenize(const std::string &text)
{
    std::vector<std::string> tokens;
    size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
            ++i;
        size_t start = i;
        while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])))
            ++i;
        if (i > start)
            tokens.push_back(text.substr(start, i - start));
    }
    return tokens;
}

std::string trim(const std::string &text)
{
    size_t b = 0, e = text.size();
    while (b < e && std::isspace(static_cast<unsigned char>(text[b])))
        ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1])))
        --e;
    return text.substr(b, e - b);
}

bool iequals(const std::string &a, const std::string &b)
{
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) !=
            std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

std::optional<double> parseNumber(const std::string &token, bool allowInfinity)
{
    if (token.empty())
        return std::nullopt;
    if (allowInfinity && (iequals(token, "infinity") || iequals(token, "inf") ||
                          iequals(token, "+infinity") || iequals(token, "+inf")))
        return HUGE_VAL;
    // strtod accepts nan/inf spellings and hex floats; only plain decimal numbers are allowed.
    for (char c : token) {
        if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
              c == 'e' || c == 'E'))
            return std::nullopt;
    }
    char *end = nullptr;
    double value = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size())
        return std::nullopt;
    if (!std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<double> parseAngleToken(const std::string &token)
{
    if (token.empty())
        return std::nullopt;
    char last = token.back();
    if (last == 'd' || last == 'D') {
        auto v = parseNumber(token.substr(0, token.size() - 1));
        if (!v)
            return std::nullopt;
        return *v * M_PI / 180.0;
    }
    if (last == 'r' || last == 'R')
        return parseNumber(token.substr(0, token.size() - 1));
    return parseNumber(token);
}

std::optional<bool> parseBoolean(const std::string &text)
{
    std::string t = trim(text);
    if (iequals(t, "true"))
        return true;
    if (iequals(t, "false"))
        return false;
    if (t.empty())
        return std::nullopt;
    char *end = nullptr;
    long v = std::strtol(t.c_str(), &end, 10);
    if (end != t.c_str() + t.size())
        return std::nullopt;
    return v != 0;
}

std::optional<Eigen::Quaterniond> parseQuaternionTokens(const std::vector<std::string> &tokens,
                                                        std::string &problem)
{
    if (tokens.size() < 4) {
        problem = "expected 4 numbers (w x y z, or an angle with d or r and an axis x y z), found " +
                  std::to_string(tokens.size());
        return std::nullopt;
    }
    const std::string &first = tokens[0];
    const bool angleAxis = !first.empty() && (first.back() == 'd' || first.back() == 'r' ||
                                              first.back() == 'D' || first.back() == 'R');
    double v[4];
    for (int i = 0; i < 4; ++i) {
        std::optional<double> x = (i == 0 && angleAxis) ? parseAngleToken(tokens[0])
                                                        : parseNumber(tokens[size_t(i)]);
        if (!x) {
            problem = "\"" + tokens[size_t(i)] + "\" is not a finite number";
            return std::nullopt;
        }
        v[i] = *x;
    }
    // Normalised stably: the plain norm of (1 0 0 1e308) overflows, and dividing by it would
    // give the zero quaternion.
    if (angleAxis) {
        Eigen::Vector3d axis(v[1], v[2], v[3]);
        if (axis.stableNorm() == 0.0) {
            problem = "the rotation axis has zero length";
            return std::nullopt;
        }
        return Eigen::Quaterniond(Eigen::AngleAxisd(v[0], unitVector(axis)));
    }
    Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
    if (q.coeffs().stableNorm() == 0.0) {
        problem = "the quaternion has zero length";
        return std::nullopt;
    }
    q.coeffs() = unitVector(Eigen::Vector4d(q.coeffs()));
    return q;
}

namespace {

template <typename Vector> Vector unit(const Vector &v)
{
    const double length = v.norm();
    if (length > 1e-150 && length < 1e150)
        return v / length;
    return v.stableNormalized();
}

} // namespace

Eigen::Vector3d unitVector(const Eigen::Vector3d &v)
{
    return unit(v);
}

Eigen::Vector4d unitVector(const Eigen::Vector4d &v)
{
    return unit(v);
}

std::string formatNumber(double value)
{
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.12g", value);
    return buffer;
}

std::string formatNumberExp(double value)
{
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17e", value);
    return buffer;
}

std::string formatVector(const Eigen::Vector3d &v)
{
    return formatNumber(v.x()) + " " + formatNumber(v.y()) + " " + formatNumber(v.z());
}

} // namespace gaitsym
