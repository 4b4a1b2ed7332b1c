// SPDX-License-Identifier: GPL-3.0-or-later
// OdeConvert: conversions between Eigen types and ODE's arrays, used only at the ODE boundary.
#pragma once

#include <Eigen/Geometry>
#include <ode/ode.h>

namespace gaitsym {

inline Eigen::Vector3d toEigen(const dReal *v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
inline Eigen::Quaterniond quaternionFromOde(const dReal *q)
{
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}
// ODE's rotation matrices are 3 × 4, row-major (the fourth column is padding).
inline Eigen::Matrix3d rotationFromOde(const dReal *r)
{
    Eigen::Matrix3d m;
    m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
    return m;
}
inline void toOde(const Eigen::Quaterniond &q, dQuaternion out)
{
    out[0] = q.w();
    out[1] = q.x();
    out[2] = q.y();
    out[3] = q.z();
}

} // namespace gaitsym
