// SPDX-License-Identifier: GPL-3.0-or-later
// Strap: the path of a muscle between its attachments, its length and rate of change, and
// the points where its tension acts on the bodies.
#pragma once

#include "config/ModelDescription.h"
#include "model/Body.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gaitsym {

// A point fixed to a body (null: the world), in the body's frame.
struct StrapAttachment {
    Body *body = nullptr;
    Eigen::Vector3d local = Eigen::Vector3d::Zero();
    Eigen::Vector3d world() const { return body ? body->pointToWorld(local) : local; }
};

// Where and in which direction the strap pulls on a body (force = tension × direction).
struct StrapForcePoint {
    Body *body = nullptr;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
};

class Strap {
public:
    explicit Strap(std::string id) : m_id(std::move(id)) {}
    virtual ~Strap() = default;
    const std::string &id() const { return m_id; }

    // Recomputes the path, length and force points; the velocity is the backward difference
    // over dt (0 when dt is 0, as at the start).
    void calculate(double dt);
    double length() const { return m_length; }
    double velocity() const { return m_velocity; }
    // Restores the length and velocity of the last step (from a model-state file), so that
    // the next step's velocity and the tension computed before it continue the saved run.
    void restore(double length, double velocity)
    {
        m_length = m_previousLength = length;
        m_velocity = velocity;
        m_hasPrevious = true;
    }

    const std::vector<StrapForcePoint> &forcePoints() const { return m_forcePoints; }
    // The path as a polyline in world coordinates (via points and wrap arcs), for drawing.
    // Straps whose drawn path costs more than their force geometry build it on demand.
    virtual const std::vector<Eigen::Vector3d> &path() const { return m_path; }
    // Recomputes the path and force points only, keeping the length and velocity (for
    // drawing a strap that the step loop does not update).
    void updatePath() { computeGeometry(); }
    void applyTension(double tension) const;
    // Bodies the strap attaches to or wraps over (each once).
    std::vector<Body *> bodies() const;

    std::string dumpHeader() const { return "Time\tBody\tXP\tYP\tZP\tFX\tFY\tFZ"; }
    void dumpRows(std::string &out, double time, double tension) const;

protected:
    // Sets m_path and m_forcePoints and returns the length.
    virtual double computeGeometry() = 0;

    std::vector<StrapForcePoint> m_forcePoints;
    std::vector<Eigen::Vector3d> m_path;

private:
    std::string m_id;
    double m_length = 0;
    double m_velocity = 0;
    double m_previousLength = 0;
    bool m_hasPrevious = false;
};

// Builds the strap of a muscle; body IDs are resolved through findBody (null for World). A
// CylinderWrap's reaction follows the wrap-reaction correction.
std::unique_ptr<Strap> createStrap(const std::string &id, const StrapDescription &description,
                                   const std::function<Body *(const std::string &)> &findBody,
                                   const CorrectionSet &corrections);

} // namespace gaitsym
