// SPDX-License-Identifier: GPL-3.0-or-later
// Geom: a contact shape (Sphere, CappedCylinder, Box) fixed to a body, and its contacts.
#pragma once

#include "config/ModelDescription.h"
#include "model/Body.h"

#include <ode/ode.h>

#include <string>
#include <vector>

namespace gaitsym {

// One contact point of the last step, with the force ODE applied through it.
struct Contact {
    dJointID joint = nullptr;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    dJointFeedback feedback{};
    const Body *body1 = nullptr; // the joint's bodies (null for the environment)
    const Body *body2 = nullptr;
};

class Geom {
public:
    Geom(const GeomDescription &description, Body *body, dSpaceID space);
    ~Geom();
    Geom(const Geom &) = delete;
    Geom &operator=(const Geom &) = delete;

    const std::string &id() const { return m_description.id; }
    const GeomDescription &description() const { return m_description; }
    Body *body() const { return m_body; }
    dGeomID odeGeom() const { return m_geom; }

    Eigen::Vector3d position() const;
    Eigen::Quaterniond orientation() const;

    // Contacts of the last step that involve this geom (owned by the Simulation).
    void clearContacts() { m_contacts.clear(); }
    void addContact(const Contact *contact) { m_contacts.push_back(contact); }
    const std::vector<const Contact *> &contacts() const { return m_contacts; }

    std::string dumpHeader() const;
    void dumpRow(std::string &row, double time) const;

private:
    GeomDescription m_description;
    Body *m_body;
    dGeomID m_geom = nullptr;
    std::vector<const Contact *> m_contacts;
};

} // namespace gaitsym
