// SPDX-License-Identifier: GPL-3.0-or-later
// NPointStrap: the polyline's length; at each point the tension pulls along the adjacent
// segments (at a via point, along both: a frictionless pulley).
#include "NPointStrap.h"

namespace gaitsym {

NPointStrap::NPointStrap(std::string id, std::vector<StrapAttachment> points)
    : Strap(std::move(id)), m_points(std::move(points))
{
    m_path.resize(m_points.size());
    m_forcePoints.resize(m_points.size());
}

double NPointStrap::computeGeometry()
{
    for (size_t i = 0; i < m_points.size(); ++i)
        m_path[i] = m_points[i].world();
    // Force points in GaitSym 2014's order: origin, insertion, then the via points. Each pulls
    // along its adjacent segments (a via point along both, unnormalised: a frictionless pulley).
    const size_t n = m_points.size();
    double length = 0;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero(); // unit vector from point i-1 to i
    for (size_t i = 0; i < n; ++i) {
        Eigen::Vector3d direction = Eigen::Vector3d::Zero();
        if (i > 0)
            direction -= previous;
        if (i + 1 < n) {
            const Eigen::Vector3d d = m_path[i + 1] - m_path[i];
            const double l = d.norm();
            length += l;
            previous = l > 0 ? Eigen::Vector3d(d / l) : Eigen::Vector3d::Zero();
            direction += previous;
        }
        const size_t slot = i == 0 ? 0 : (i == n - 1 ? 1 : i + 1);
        m_forcePoints[slot] = {m_points[i].body, m_path[i], direction};
    }
    return length;
}

} // namespace gaitsym
