// SPDX-License-Identifier: GPL-3.0-or-later
// TwoCylinderWrapStrap: the shortest taut path origin → cylinder 1 → cylinder 2 → insertion,
// in the cylinders' frame (both axes along Z). Across the axes it is tangent segments and arcs;
// unrolled, it is a straight line, so the height changes at a constant slope and the length is
// √(P² + Δz²) for the planar length P, as in GaitSym 2014's single-cylinder wrap. A cylinder
// whose arc would not be in (0, π] is not touched (or released at the 180° limit): the path
// falls back to wrapping the other cylinder alone, or to the straight line. Each wrapped
// cylinder takes the pulls of the two free segments at its tangent points, the reaction of a
// frictionless rope, so the forces on all bodies sum to zero and do the path's virtual work.
#include "TwoCylinderWrapStrap.h"

#include <cmath>

namespace gaitsym {

namespace {

constexpr double smallAngle = 1e-10;
constexpr int arcSegments = 16;

Eigen::Vector2d perpendicular(const Eigen::Vector2d &v) {
    return {-v.y(), v.x()};
}

// The tangent segment leaving circle a and arriving at circle b, each passed in the sense of
// its signed radius. With t the segment's direction and n = t turned by +90°, the contact
// points are c − R n, so (c_b − c_a)·n = R_b − R_a fixes t. False when no such line exists.
bool tangentSegment(const TwoCylinderWrapStrap::Circle &a, const TwoCylinderWrapStrap::Circle &b,
                    double &angle, Eigen::Vector2d &start, Eigen::Vector2d &end) {
    const Eigen::Vector2d between = b.centre - a.centre;
    const double distance = between.norm();
    if (distance == 0)
        return false;
    const double offset = (b.radius - a.radius) / distance;
    if (std::abs(offset) > 1)
        return false;
    angle = std::atan2(between.y(), between.x()) - std::asin(offset);
    const Eigen::Vector2d n = perpendicular(Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    start = a.centre - a.radius * n;
    end = b.centre - b.radius * n;
    return true;
}

} // namespace

TwoCylinderWrapStrap::TwoCylinderWrapStrap(std::string id, StrapAttachment origin,
                                           StrapAttachment insertion, Body *cylinderBody,
                                           const Eigen::Vector3d &centre1, double radius1,
                                           const Eigen::Vector3d &centre2, double radius2,
                                           const Eigen::Quaterniond &orientation)
    : Strap(std::move(id)), m_origin(origin), m_insertion(insertion), m_cylinderBody(cylinderBody),
      m_centre1(centre1), m_centre2(centre2), m_radius1(radius1), m_radius2(radius2),
      m_orientation(orientation.normalized()) {
    // Origin, insertion, then each cylinder's arrival and departure tangent points.
    m_forcePoints.resize(6);
}

bool TwoCylinderWrapStrap::planarPath(const Circle *circles, int count, PlanarPath &path) {
    path.circles = count;
    path.length = 0;
    for (int k = 0; k + 1 < count; ++k) {
        if (!tangentSegment(circles[k], circles[k + 1], path.direction[k], path.start[k],
                            path.end[k]))
            return false;
        path.length += (path.end[k] - path.start[k]).norm();
    }
    // The arc on each inner circle turns the path from one segment's direction to the next,
    // in the circle's sense.
    path.arc.fill(0);
    for (int k = 1; k + 1 < count; ++k) {
        const double sense = circles[k].radius > 0 ? 1.0 : -1.0;
        double arc = sense * (path.direction[k] - path.direction[k - 1]);
        arc -= 2 * M_PI * std::floor(arc / (2 * M_PI));
        if (arc > M_PI || arc < smallAngle)
            return false;
        path.arc[k] = arc;
        path.length += std::abs(circles[k].radius) * arc;
    }
    return true;
}

double TwoCylinderWrapStrap::computeGeometry() {
    const Eigen::Vector3d oWorld = m_origin.world(), iWorld = m_insertion.world();
    // The cylinders' frame in the world, with cylinder 1's centre at its origin.
    const Eigen::Quaterniond bodyQ = m_cylinderBody ? m_cylinderBody->orientation().normalized()
                                                    : Eigen::Quaterniond::Identity();
    const Eigen::Vector3d bodyP =
        m_cylinderBody ? m_cylinderBody->position() : Eigen::Vector3d::Zero();
    const Eigen::Quaterniond q = bodyQ * m_orientation;
    const Eigen::Vector3d centre1 = bodyP + bodyQ * m_centre1;
    const Eigen::Vector3d centre2 = bodyP + bodyQ * m_centre2;
    auto toWorldPoint = [&](const Eigen::Vector3d &c) { return Eigen::Vector3d(centre1 + q * c); };
    const Eigen::Vector3d o = q.conjugate() * (oWorld - centre1);
    const Eigen::Vector3d i = q.conjugate() * (iWorld - centre1);
    const Eigen::Vector3d c2 = m_orientation.conjugate() * (m_centre2 - m_centre1);

    const Circle origin{o.head<2>(), 0}, insertion{i.head<2>(), 0};
    const Circle cylinder1{Eigen::Vector2d::Zero(), m_radius1}, cylinder2{c2.head<2>(), m_radius2};

    m_path.clear();
    auto unloaded = [&](int slot, const Eigen::Vector3d &centre) {
        m_forcePoints[slot] = {m_cylinderBody, centre, Eigen::Vector3d::Zero()};
        m_forcePoints[slot + 1] = m_forcePoints[slot];
    };

    // An end inside a cylinder: no force, the length is kept (as in the single wrap).
    auto inside = [](const Circle &point, const Circle &cylinder) {
        return (point.centre - cylinder.centre).norm() < std::abs(cylinder.radius);
    };
    if (inside(origin, cylinder1) || inside(origin, cylinder2) || inside(insertion, cylinder1) ||
        inside(insertion, cylinder2)) {
        m_wrap = Wrap::Inside;
        m_forcePoints[0] = {m_origin.body, oWorld, Eigen::Vector3d::Zero()};
        m_forcePoints[1] = {m_insertion.body, iWorld, Eigen::Vector3d::Zero()};
        unloaded(2, centre1);
        unloaded(4, centre2);
        m_path = {oWorld, iWorld};
        return m_lastLength;
    }

    // The candidate paths: over both cylinders when both are touched; otherwise over one alone
    // when the other is clear of the segment that passes it (the shorter if both qualify, and
    // any single wrap that exists when neither is clear); otherwise the straight line.
    const Circle both[] = {origin, cylinder1, cylinder2, insertion};
    const Circle only1[] = {origin, cylinder1, insertion};
    const Circle only2[] = {origin, cylinder2, insertion};
    PlanarPath path, path1, path2;
    const Circle *circles = nullptr;
    std::array<int, 2> slots{}; // the force slots of the inner circles' cylinders
    if (planarPath(both, 4, path)) {
        m_wrap = Wrap::Both;
        circles = both;
        slots = {2, 4};
    } else {
        auto touches = [](const Eigen::Vector2d &from, const Circle &cylinder,
                          const Eigen::Vector2d &to) {
            const Circle test[] = {{from, 0}, cylinder, {to, 0}};
            PlanarPath unused;
            return planarPath(test, 3, unused);
        };
        const bool wraps1 = planarPath(only1, 3, path1);
        const bool wraps2 = planarPath(only2, 3, path2);
        const bool clear1 = wraps1 && !touches(path1.start[1], cylinder2, insertion.centre);
        const bool clear2 = wraps2 && !touches(origin.centre, cylinder1, path2.end[0]);
        bool use1 = clear1, use2 = clear2;
        if (!clear1 && !clear2) {
            use1 = wraps1;
            use2 = wraps2;
        }
        if (use1 && use2) {
            use1 = path1.length <= path2.length;
            use2 = !use1;
        }
        if (use1) {
            m_wrap = Wrap::Cylinder1;
            path = path1;
            circles = only1;
            slots = {2, 0};
        } else if (use2) {
            m_wrap = Wrap::Cylinder2;
            path = path2;
            circles = only2;
            slots = {4, 0};
        }
    }

    if (!circles) {
        m_wrap = Wrap::Straight;
        const Eigen::Vector3d line = iWorld - oWorld;
        const double length = line.norm();
        const Eigen::Vector3d u = length > 0 ? Eigen::Vector3d(line / length) : line;
        m_forcePoints[0] = {m_origin.body, oWorld, u};
        m_forcePoints[1] = {m_insertion.body, iWorld, -u};
        unloaded(2, centre1);
        unloaded(4, centre2);
        m_path = {oWorld, iWorld};
        m_lastLength = length;
        return length;
    }

    // Unrolled, the path is a straight line: the height rises by Δz over the planar length P at
    // a constant slope, and every segment's direction is (P t, Δz) / L.
    const int segments = path.circles - 1;
    const double dz = i.z() - o.z();
    const double planar = path.length;
    const double length = std::sqrt(planar * planar + dz * dz);
    auto height = [&](double unrolled) { return o.z() + dz * unrolled / planar; };
    std::array<double, PlanarPath::maxCircles - 1> uStart{}, uEnd{};
    std::array<Eigen::Vector3d, PlanarPath::maxCircles - 1> direction;
    double unrolled = 0;
    for (int k = 0; k < segments; ++k) {
        unrolled += std::abs(circles[k].radius) * path.arc[k];
        uStart[k] = unrolled;
        unrolled += (path.end[k] - path.start[k]).norm();
        uEnd[k] = unrolled;
        const Eigen::Vector3d d(std::cos(path.direction[k]) * planar,
                                std::sin(path.direction[k]) * planar, dz);
        direction[k] = q * (d / length);
    }
    auto point = [&](const Eigen::Vector2d &p, double u) {
        return toWorldPoint(Eigen::Vector3d(p.x(), p.y(), height(u)));
    };

    m_forcePoints[0] = {m_origin.body, oWorld, direction[0]};
    m_forcePoints[1] = {m_insertion.body, iWorld, -direction[segments - 1]};
    unloaded(2, centre1);
    unloaded(4, centre2);
    m_path.push_back(oWorld);
    for (int k = 1; k < segments; ++k) {
        // The rope on a cylinder is pulled back along the segment it arrives by and on along
        // the segment it leaves by; it passes both pulls to the cylinder.
        const int slot = slots[size_t(k - 1)];
        m_forcePoints[slot] = {m_cylinderBody, point(path.end[k - 1], uEnd[k - 1]),
                               -direction[k - 1]};
        m_forcePoints[slot + 1] = {m_cylinderBody, point(path.start[k], uStart[k]), direction[k]};
        // The drawn arc, from the arrival tangent point in the cylinder's sense.
        const Eigen::Vector2d c = circles[k].centre;
        const double r = std::abs(circles[k].radius);
        const double sense = circles[k].radius > 0 ? 1.0 : -1.0;
        const Eigen::Vector2d arrival = path.end[k - 1] - c;
        const double start = std::atan2(arrival.y(), arrival.x());
        for (int s = 0; s <= arcSegments; ++s) {
            const double f = double(s) / arcSegments;
            const double a = start + sense * path.arc[k] * f;
            const Eigen::Vector2d p = c + r * Eigen::Vector2d(std::cos(a), std::sin(a));
            m_path.push_back(point(p, uEnd[k - 1] + (uStart[k] - uEnd[k - 1]) * f));
        }
    }
    m_path.push_back(iWorld);
    m_lastLength = length;
    return length;
}

} // namespace gaitsym
