// SPDX-License-Identifier: GPL-3.0-or-later
// Geom: ODE collision shapes with an offset from their body; the geom dump with its contacts.
#include "Geom.h"

#include "io/Columns.h"
#include "model/OdeConvert.h"

namespace gaitsym {

Geom::Geom(const GeomDescription &d, Body *body, dSpaceID space) : m_description(d), m_body(body)
{
    switch (d.type) {
    case GeomType::Sphere:
        m_geom = dCreateSphere(space, d.radius);
        break;
    case GeomType::CappedCylinder:
        m_geom = dCreateCapsule(space, d.radius, d.length);
        break;
    case GeomType::Box:
        m_geom = dCreateBox(space, d.dimensions.x(), d.dimensions.y(), d.dimensions.z());
        break;
    }
    dGeomSetData(m_geom, this);
    dGeomSetBody(m_geom, body->odeBody());
    dGeomSetOffsetPosition(m_geom, d.offset.x(), d.offset.y(), d.offset.z());
    dQuaternion q;
    toOde(d.offsetOrientation, q);
    dGeomSetOffsetQuaternion(m_geom, q);
}

Geom::~Geom() { dGeomDestroy(m_geom); }

Eigen::Vector3d Geom::position() const { return toEigen(dGeomGetPosition(m_geom)); }

Eigen::Quaterniond Geom::orientation() const
{
    dQuaternion q;
    dGeomGetQuaternion(m_geom, q);
    return quaternionFromOde(q);
}

std::string Geom::dumpHeader() const
{
    return "Time\tXP\tYP\tZP\tQW\tQX\tQY\tQZ\tNContacts\tBody1\tBody2\tXC\tYC\tZC\tFX1\tFY1\tFZ1\t"
           "TX1\tTY1\tTZ1\tFX2\tFY2\tFZ2\tTX2\tTY2\tTZ2";
}

void Geom::dumpRow(std::string &row, double time) const
{
    appendNumber(row, time);
    appendVector(row, position());
    appendQuaternion(row, orientation());
    appendNumber(row, double(m_contacts.size()));
    // Each contact: this geom's body first, then the other ("Static_Environment" for the
    // world), the contact point, and the force and torque on each of the two bodies.
    for (const Contact *c : m_contacts) {
        const bool ownFirst = c->body1 == m_body;
        const Body *other = ownFirst ? c->body2 : c->body1;
        appendText(row, m_body->id());
        appendText(row, other ? other->id() : "Static_Environment");
        appendVector(row, c->position);
        const dJointFeedback &f = c->feedback;
        if (ownFirst) {
            for (const dReal *v : {f.f1, f.t1, f.f2, f.t2})
                appendVector(row, toEigen(v));
        } else {
            for (const dReal *v : {f.f2, f.t2, f.f1, f.t1})
                appendVector(row, toEigen(v));
        }
    }
}

} // namespace gaitsym
