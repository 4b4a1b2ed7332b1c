// SPDX-License-Identifier: GPL-3.0-or-later
// TwoCylinderWrapStrap: a path from origin to insertion that wraps over two parallel,
// infinitely long cylinders fixed to one body, when the straight line would cut through them.
#pragma once

#include "Strap.h"

#include <array>

namespace gaitsym {

class TwoCylinderWrapStrap : public Strap {
public:
    // The centres and the shared orientation are in the cylinder body's frame (axis = local
    // Z); each radius's sign picks the side the path passes that cylinder on (positive:
    // anticlockwise about the axis, by the right-hand rule, going from origin to insertion).
    TwoCylinderWrapStrap(std::string id, StrapAttachment origin, StrapAttachment insertion,
                         Body *cylinderBody, const Eigen::Vector3d &centre1, double radius1,
                         const Eigen::Vector3d &centre2, double radius2,
                         const Eigen::Quaterniond &orientation);

    // Which cylinders the current path wraps over.
    enum class Wrap { Inside, Straight, Cylinder1, Cylinder2, Both };
    Wrap wrap() const { return m_wrap; }

    // A circle in the plane across the axes: centre and signed radius (0: a point).
    struct Circle {
        Eigen::Vector2d centre = Eigen::Vector2d::Zero();
        double radius = 0;
    };
    // The planar part of a taut path from a point, over circles, to a point: the tangent
    // segments between successive circles and the arcs on the inner ones.
    struct PlanarPath {
        static constexpr int maxCircles = 4;
        int circles = 0;
        std::array<Eigen::Vector2d, maxCircles - 1> start, end; // each segment's ends
        std::array<double, maxCircles - 1> direction{};         // each segment's angle
        std::array<double, maxCircles> arc{};                   // arc angle on circle k
        double length = 0;                                      // planar (unrolled) length
    };
    // Fills path for the circles (the first and last of radius 0). Returns false when a
    // tangent does not exist (a point inside a circle, overlapping circles that must be
    // crossed between) or an arc is not in (0, π] (the circle is not touched, or the wrap
    // would pass the 180° limit).
    static bool planarPath(const Circle *circles, int count, PlanarPath &path);

protected:
    double computeGeometry() override;

private:
    StrapAttachment m_origin, m_insertion;
    Body *m_cylinderBody;
    Eigen::Vector3d m_centre1, m_centre2;
    double m_radius1, m_radius2;
    Eigen::Quaterniond m_orientation;
    double m_lastLength = 0;
    Wrap m_wrap = Wrap::Straight;
};

} // namespace gaitsym
