// SPDX-License-Identifier: GPL-3.0-or-later
// Body: mass properties, starting state and damping set on an ODE body; its dump row.
#include "Body.h"

#include "OdeConvert.h"
#include "io/Columns.h"

#include <cmath>

namespace gaitsym {

Body::Body(const BodyDescription &d, dWorldID world) : m_description(d)
{
    m_body = dBodyCreate(world);
    dMass mass;
    const Eigen::Matrix3d &I = d.inertia;
    dMassSetParameters(&mass, d.mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2),
                       I(1, 2));
    dBodySetMass(m_body, &mass);
    dBodySetPosition(m_body, d.position.x(), d.position.y(), d.position.z());
    dQuaternion q;
    toOde(d.orientation, q);
    dBodySetQuaternion(m_body, q);
    dBodySetLinearVel(m_body, d.linearVelocity.x(), d.linearVelocity.y(), d.linearVelocity.z());
    dBodySetAngularVel(m_body, d.angularVelocity.x(), d.angularVelocity.y(),
                       d.angularVelocity.z());
    if (d.linearDamping)
        dBodySetLinearDamping(m_body, *d.linearDamping);
    if (d.angularDamping)
        dBodySetAngularDamping(m_body, *d.angularDamping);
    if (d.linearDampingThreshold)
        dBodySetLinearDampingThreshold(m_body, *d.linearDampingThreshold);
    if (d.angularDampingThreshold)
        dBodySetAngularDampingThreshold(m_body, *d.angularDampingThreshold);
    if (d.maxAngularSpeed)
        dBodySetMaxAngularSpeed(m_body, *d.maxAngularSpeed);
    dBodySetData(m_body, this);
}

Body::~Body() { dBodyDestroy(m_body); }

Eigen::Vector3d Body::position() const { return toEigen(dBodyGetPosition(m_body)); }
Eigen::Quaterniond Body::orientation() const
{
    return quaternionFromOde(dBodyGetQuaternion(m_body));
}
Eigen::Matrix3d Body::rotation() const { return rotationFromOde(dBodyGetRotation(m_body)); }
Eigen::Vector3d Body::linearVelocity() const { return toEigen(dBodyGetLinearVel(m_body)); }
Eigen::Vector3d Body::angularVelocity() const { return toEigen(dBodyGetAngularVel(m_body)); }

Eigen::Vector3d Body::pointToWorld(const Eigen::Vector3d &local) const
{
    // dBodyGetRelPointPos's arithmetic in its order (R local, then + position), done here:
    // reading back the three doubles ODE stores one by one into a dVector3 stalls the load
    // that follows (store forwarding), which made this a tenth of a strap's cost.
    const dReal *r = dBodyGetRotation(m_body), *p = dBodyGetPosition(m_body);
    const double x = local.x(), y = local.y(), z = local.z();
    return {r[0] * x + r[1] * y + r[2] * z + p[0], r[4] * x + r[5] * y + r[6] * z + p[1],
            r[8] * x + r[9] * y + r[10] * z + p[2]};
}

Eigen::Vector3d Body::pointToLocal(const Eigen::Vector3d &world) const
{
    dVector3 out;
    dBodyGetPosRelPoint(m_body, world.x(), world.y(), world.z(), out);
    return toEigen(out);
}

Eigen::Matrix3d Body::worldInertia() const
{
    const Eigen::Matrix3d R = orientation().normalized().toRotationMatrix();
    return R * m_description.inertia * R.transpose();
}

int Body::boundsError() const
{
    const Eigen::Vector3d p = position(), v = linearVelocity(), w = angularVelocity();
    const Eigen::Quaterniond q = orientation();
    if (!p.allFinite() || !v.allFinite() || !w.allFinite() || !q.coeffs().allFinite())
        return 7;
    for (int i = 0; i < 3; ++i)
        if (p[i] < m_description.positionLowBound[i] || p[i] > m_description.positionHighBound[i])
            return 1 + i;
    for (int i = 0; i < 3; ++i)
        if (v[i] < m_description.linearVelocityLowBound[i] ||
            v[i] > m_description.linearVelocityHighBound[i])
            return 4 + i;
    return 0;
}

std::string Body::dumpHeader() const
{
    return "Time\tXP\tYP\tZP\tXV\tYV\tZV\tQW\tQX\tQY\tQZ\tRVX\tRVY\tRVZ\tLKEX\tLKEY\tLKEZ\tRKE\tGPE";
}

void Body::dumpRow(std::string &row, double time, const Eigen::Vector3d &gravity) const
{
    const Eigen::Vector3d p = position(), v = linearVelocity(), w = angularVelocity();
    const double m = m_description.mass;
    appendNumber(row, time);
    appendVector(row, p);
    appendVector(row, v);
    appendQuaternion(row, orientation());
    appendVector(row, w);
    // Linear kinetic energy per axis, rotational kinetic energy, gravitational potential energy.
    appendVector(row, Eigen::Vector3d(0.5 * m * v.array().square().matrix()));
    appendNumber(row, 0.5 * w.dot(worldInertia() * w));
    appendNumber(row, -m * gravity.dot(p));
}

} // namespace gaitsym
