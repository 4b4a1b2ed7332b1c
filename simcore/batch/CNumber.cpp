// SPDX-License-Identifier: GPL-3.0-or-later
// CNumber: strtod and strtol in the "C" locale, for the genome and template readers.
#include "CNumber.h"

#include <cctype>
#include <cerrno>
#include <clocale>
#include <cstdlib>

#include <locale.h>

namespace gaitsym {

namespace {

locale_t cLocale()
{
    static const locale_t locale = newlocale(LC_ALL_MASK, "C", locale_t(nullptr));
    return locale;
}

bool startsWithSpace(const std::string &token)
{
    return token.empty() || std::isspace(static_cast<unsigned char>(token.front()));
}

} // namespace

double strtodC(const char *text, char **end)
{
    return strtod_l(text, end, cLocale());
}

std::optional<double> parseCNumber(const std::string &token)
{
    // strtod skips leading white space; a token has none.
    if (startsWithSpace(token))
        return std::nullopt;
    char *end = nullptr;
    const double value = strtodC(token.c_str(), &end);
    if (end != token.c_str() + token.size())
        return std::nullopt;
    return value;
}

std::optional<long long> parseCInteger(const std::string &token)
{
    if (startsWithSpace(token))
        return std::nullopt;
    size_t i = token[0] == '-' || token[0] == '+' ? 1 : 0;
    if (i == token.size())
        return std::nullopt;
    for (; i < token.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(token[i])))
            return std::nullopt;
    errno = 0;
    const long long value = std::strtoll(token.c_str(), nullptr, 10);
    if (errno == ERANGE)
        return std::nullopt;
    return value;
}

} // namespace gaitsym
