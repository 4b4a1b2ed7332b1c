// SPDX-License-Identifier: GPL-3.0-or-later
// Mirror: each quantity's reflection, written from M = diag(±1) directly (no general matrix
// products where a sign change is exact).
#include "Mirror.h"

namespace gaitsym {

Mirror::Mirror(int axis) : m_axis(axis < 0 || axis > 2 ? 1 : axis)
{
    m_matrix.setIdentity();
    m_matrix(m_axis, m_axis) = -1;
}

std::optional<Mirror> Mirror::fromAxisName(const std::string &name)
{
    if (name == "x" || name == "X")
        return Mirror(0);
    if (name == "y" || name == "Y")
        return Mirror(1);
    if (name == "z" || name == "Z")
        return Mirror(2);
    return std::nullopt;
}

Eigen::Vector3d Mirror::point(const Eigen::Vector3d &p) const
{
    Eigen::Vector3d m = p;
    m[m_axis] = -m[m_axis];
    return m;
}

Eigen::Vector3d Mirror::axial(const Eigen::Vector3d &v) const
{
    return -point(v);
}

Eigen::Quaterniond Mirror::orientation(const Eigen::Quaterniond &q) const
{
    // q = (cos θ/2, sin θ/2 a) and M R(a, θ) M = R(−M a, θ).
    const Eigen::Vector3d v = axial(q.vec());
    return Eigen::Quaterniond(q.w(), v.x(), v.y(), v.z());
}

Eigen::Quaterniond Mirror::axialZOrientation(const Eigen::Quaterniond &q) const
{
    // M R M_z = (M R M)(M M_z), and M M_z is a half turn about the axis that is neither k nor
    // z: about x for k = y, about y for k = x; for k = z, M = M_z and nothing is added.
    const Eigen::Quaterniond mirrored = orientation(q);
    if (m_axis == 2)
        return mirrored;
    const Eigen::Vector3d about = m_axis == 1 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return mirrored * Eigen::Quaterniond(0, about.x(), about.y(), about.z());
}

Eigen::Matrix3d Mirror::inertia(const Eigen::Matrix3d &I) const
{
    Eigen::Matrix3d m = I;
    for (int i = 0; i < 3; ++i)
        if (i != m_axis) {
            m(i, m_axis) = -m(i, m_axis);
            m(m_axis, i) = -m(m_axis, i);
        }
    return m;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> Mirror::bounds(const Eigen::Vector3d &low,
                                                           const Eigen::Vector3d &high) const
{
    Eigen::Vector3d l = low, h = high;
    l[m_axis] = -high[m_axis];
    h[m_axis] = -low[m_axis];
    return {l, h};
}

std::string mirrorName(const std::string &name, const std::string &left, const std::string &right)
{
    if (left.empty() || right.empty())
        return name;
    std::string out;
    for (size_t i = 0; i < name.size();) {
        if (name.compare(i, left.size(), left) == 0) {
            out += right;
            i += left.size();
        } else if (name.compare(i, right.size(), right) == 0) {
            out += left;
            i += right.size();
        } else {
            out += name[i++];
        }
    }
    return out;
}

} // namespace gaitsym
