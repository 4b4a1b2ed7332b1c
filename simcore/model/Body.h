// SPDX-License-Identifier: GPL-3.0-or-later
// Body: a rigid body of the model, owning its ODE body.
#pragma once

#include "config/ModelDescription.h"

#include <ode/ode.h>

#include <string>

namespace gaitsym {

class Body {
public:
    Body(const BodyDescription &description, dWorldID world);
    ~Body();
    Body(const Body &) = delete;
    Body &operator=(const Body &) = delete;

    const std::string &id() const { return m_description.id; }
    const BodyDescription &description() const { return m_description; }
    dBodyID odeBody() const { return m_body; }

    Eigen::Vector3d position() const;
    Eigen::Quaterniond orientation() const;
    // The body-to-world rotation as ODE keeps it (computed from the quaternion each step).
    Eigen::Matrix3d rotation() const;
    Eigen::Vector3d linearVelocity() const;
    Eigen::Vector3d angularVelocity() const;
    Eigen::Vector3d pointToWorld(const Eigen::Vector3d &local) const;
    Eigen::Vector3d pointToLocal(const Eigen::Vector3d &world) const;
    double mass() const { return m_description.mass; }
    // The inertia tensor about the COM in world axes.
    Eigen::Matrix3d worldInertia() const;

    // 0 when within bounds; 1-3 position below/above bound on X/Y/Z, 4-6 velocity, 7 not finite.
    int boundsError() const;

    std::string dumpHeader() const;
    void dumpRow(std::string &row, double time, const Eigen::Vector3d &gravity) const;

private:
    BodyDescription m_description;
    dBodyID m_body = nullptr;
};

} // namespace gaitsym
