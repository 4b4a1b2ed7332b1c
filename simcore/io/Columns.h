// SPDX-License-Identifier: GPL-3.0-or-later
// Columns: appends tab-separated numbers (17 significant digits) to a dump row.
#pragma once

#include <Eigen/Geometry>

#include <string>

namespace gaitsym {

inline void appendNumber(std::string &row, double value)
{
    char buffer[40];
    int n = std::snprintf(buffer, sizeof buffer, "%.17g", value);
    if (!row.empty())
        row += '\t';
    row.append(buffer, size_t(n));
}

inline void appendVector(std::string &row, const Eigen::Vector3d &v)
{
    appendNumber(row, v.x());
    appendNumber(row, v.y());
    appendNumber(row, v.z());
}

inline void appendQuaternion(std::string &row, const Eigen::Quaterniond &q)
{
    appendNumber(row, q.w());
    appendNumber(row, q.x());
    appendNumber(row, q.y());
    appendNumber(row, q.z());
}

inline void appendText(std::string &row, const std::string &text)
{
    if (!row.empty())
        row += '\t';
    row += text;
}

} // namespace gaitsym
