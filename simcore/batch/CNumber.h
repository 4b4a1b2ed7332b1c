// SPDX-License-Identifier: GPL-3.0-or-later
// CNumber: numbers read as GaitSym 2014 read them, with C's strtod and strtol, in the "C"
// locale whatever the process's locale is (a desktop application's locale may use a decimal
// comma).
#pragma once

#include <optional>
#include <string>

namespace gaitsym {

// strtod in the "C" locale: decimal and hexadecimal forms, inf, nan; `end` as strtod sets it.
double strtodC(const char *text, char **end);

// A whole token as one strtod number (no leading or trailing space or other characters).
std::optional<double> parseCNumber(const std::string &token);

// A whole token as one base-10 integer (an optional sign and digits), within `long long`.
std::optional<long long> parseCInteger(const std::string &token);

} // namespace gaitsym
