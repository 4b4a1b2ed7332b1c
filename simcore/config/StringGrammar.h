// SPDX-License-Identifier: GPL-3.0-or-later
// StringGrammar: the token-level grammar of GaitSym attribute values (numbers, angles with
// d/r suffixes, booleans, quaternions including the angle-axis form).
#pragma once

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

std::vector<std::string> tokenize(const std::string &text);
std::string trim(const std::string &text);
bool iequals(const std::string &a, const std::string &b);

// A whole token as a finite double. With allowInfinity, "infinity"/"inf" (any case) give +inf.
std::optional<double> parseNumber(const std::string &token, bool allowInfinity = false);

// A token that may end in `d` (degrees) or `r` (radians); returns radians.
std::optional<double> parseAngleToken(const std::string &token);

// true/false (any case) or an integer (non-zero is true), as GaitSym 2014 reads booleans.
std::optional<bool> parseBoolean(const std::string &text);

// Four tokens "w x y z", or "angle ax ay az" when the first token ends in d or r. The result is
// normalised; a zero quaternion or axis gives an error message in `problem`.
std::optional<Eigen::Quaterniond> parseQuaternionTokens(const std::vector<std::string> &tokens,
                                                        std::string &problem);

// v / |v| without overflow or underflow: exactly Eigen's normalized() where |v| is an ordinary
// number (so results stay the same bit for bit), with the largest component divided out first
// where |v|² would overflow or underflow. v must not be zero.
Eigen::Vector3d unitVector(const Eigen::Vector3d &v);
Eigen::Vector4d unitVector(const Eigen::Vector4d &v);

std::string formatNumber(double value);                 // 12 significant digits, for messages
std::string formatNumberExp(double value);              // %.17e, as model-state files use
std::string formatVector(const Eigen::Vector3d &v);     // "x y z", as formatNumber

} // namespace gaitsym
