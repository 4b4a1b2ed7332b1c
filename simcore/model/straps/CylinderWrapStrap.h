// SPDX-License-Identifier: GPL-3.0-or-later
// CylinderWrapStrap: a path from origin to insertion that wraps over an infinitely long
// cylinder fixed to a body, when the straight line would cut through it.
#pragma once

#include "Strap.h"

namespace gaitsym {

class CylinderWrapStrap : public Strap {
public:
    // Where the cylinder's body takes the rope's pull: GaitSym 2014's single force on the axis
    // at the middle of the arc's height, or (the wrap-reaction correction) the pull at each
    // tangent point.
    enum class Reaction { OnAxis, AtTangentPoints };
    // The cylinder's centre and orientation are in its body's frame (axis = local Z). A
    // negative radius wraps the other way round.
    CylinderWrapStrap(std::string id, StrapAttachment origin, StrapAttachment insertion,
                      Body *cylinderBody, const Eigen::Vector3d &centre,
                      const Eigen::Quaterniond &orientation, double radius, Reaction reaction);
    bool wrapping() const { return m_wrapping; }
    // The drawn path: the origin, the arc in 16 segments, the insertion (built on demand).
    const std::vector<Eigen::Vector3d> &path() const override;

    // The wrap in the cylinder's frame (axis Z through the origin), wrapping anticlockwise
    // about +Z from origin o to insertion i over radius r > 0. Returns false (and leaves the
    // outputs untouched) when a point lies inside the cylinder. When wrapping, t1 and t2 are
    // the tangent points and the arc angle is in arc; otherwise arc is 0.
    struct Wrap {
        double length = 0;
        Eigen::Vector3d originDirection, insertionDirection; // unit, pulling each end
        Eigen::Vector3d t1, t2;
        double arc = 0;
    };
    static bool wrap(const Eigen::Vector3d &o, const Eigen::Vector3d &i, double r, Wrap &out);
    // The same wrap computed by angles (acos, atan2, cos, sin), as GaitSym 2014 computes it.
    static bool wrapByAngles(const Eigen::Vector3d &o, const Eigen::Vector3d &i, double r,
                             Wrap &out);

protected:
    double computeGeometry() override;

private:
    static void straightLine(const Eigen::Vector3d &o, const Eigen::Vector3d &i, Wrap &out);
    double computeAsGaitSym2014();
    double computeWithTangentReaction();
    void cylinderAtRest(const Eigen::Vector3d &centre);
    double endInside(const Eigen::Vector3d &oWorld, const Eigen::Vector3d &iWorld,
                     const Eigen::Vector3d &centre);
    void keepArc(const Eigen::Matrix3d &frame, const Eigen::Vector3d &centre, const Wrap &w);

    StrapAttachment m_origin, m_insertion;
    Body *m_cylinderBody;
    Eigen::Vector3d m_centre;
    // The cylinder's orientation in its body's frame, and its axes (columns), Y negated for a
    // negative radius.
    Eigen::Quaterniond m_orientation;
    Eigen::Matrix3d m_axes;
    double m_radius;
    Eigen::Quaterniond m_orientationQ;
    Reaction m_reaction;
    bool m_wrapping = false;
    double m_lastLength = 0;
    // The last wrap, for the drawn path: the cylinder frame in the world and the arc.
    Eigen::Matrix3d m_frame = Eigen::Matrix3d::Identity(); // m_axes in the world
    Eigen::Vector3d m_frameCentre = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_t1 = Eigen::Vector3d::Zero(); // the first tangent point (cylinder frame)
    double m_arc = 0, m_z1 = 0, m_z2 = 0;
    mutable std::vector<Eigen::Vector3d> m_drawnPath;
};

} // namespace gaitsym
