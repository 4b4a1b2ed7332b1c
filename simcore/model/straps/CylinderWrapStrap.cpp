// CylinderWrapStrap: GaitSym 2014's single-cylinder wrap. In the cylinder's frame each end's
// tangent point follows from the right triangle (distance d from the axis, radius r): the
// tangent length is d sin φ with φ = acos(r / d). The path leaves the origin anticlockwise about
// +Z, runs along the surface over the arc angle ρ = α2 − α1 (taken in [0, 2π)), and the height
// changes at a constant slope, so the wrapped length is √((l1 + r ρ + l2)² + Δz²). There is no
// wrap when ρ > π (the 180° limit) or ρ ≈ 0: the path is the straight line. The cylinder's body
// takes the rope's pull at the two tangent points, −T u_origin and −T u_insertion: the same net
// force as GaitSym 2014's single force on the axis, with the moment a frictionless rope really
// exerts (GaitSym 2014's on-axis force is exact only for turns about lines along the axis).
#include "CylinderWrapStrap.h"

#include <cmath>

namespace gaitsym {

CylinderWrapStrap::CylinderWrapStrap(std::string id, StrapAttachment origin,
                                     StrapAttachment insertion, Body *cylinderBody,
                                     const Eigen::Vector3d &centre,
                                     const Eigen::Quaterniond &orientation, double radius)
    : Strap(std::move(id)), m_origin(origin), m_insertion(insertion),
      m_cylinderBody(cylinderBody), m_centre(centre), m_orientation(orientation.normalized()),
      m_radius(radius)
{
    m_forcePoints.resize(4);
}

bool CylinderWrapStrap::wrap(const Eigen::Vector3d &o, const Eigen::Vector3d &i, double r,
                             Wrap &out)
{
    const double d1 = std::sqrt(o.x() * o.x() + o.y() * o.y());
    const double d2 = std::sqrt(i.x() * i.x() + i.y() * i.y());
    if (d1 <= r || d2 <= r)
        return false;
    // Tangent points: the direction to each end turned by φ = acos(r / d), anticlockwise for
    // the origin and clockwise for the insertion (cos φ = r / d, sin φ = l / d), without
    // evaluating the angles themselves.
    const double l1 = std::sqrt(d1 * d1 - r * r), l2 = std::sqrt(d2 * d2 - r * r);
    const double c1 = r / d1, s1 = l1 / d1, c2 = r / d2, s2 = l2 / d2;
    const double ux = o.x() / d1, uy = o.y() / d1, vx = i.x() / d2, vy = i.y() / d2;
    const double t1x = r * (ux * c1 - uy * s1), t1y = r * (ux * s1 + uy * c1);
    const double t2x = r * (vx * c2 + vy * s2), t2y = r * (-vx * s2 + vy * c2);
    // The arc from t1 anticlockwise to t2, in [0, 2π).
    double rho = std::atan2(t1x * t2y - t1y * t2x, t1x * t2x + t1y * t2y);
    if (rho < 0)
        rho += 2 * M_PI;
    if (rho > M_PI || rho < 1e-10) {
        const Eigen::Vector3d line = i - o;
        out.length = line.norm();
        out.originDirection = line / out.length;
        out.insertionDirection = -out.originDirection;
        out.arc = 0;
        return true;
    }
    const double c = r * rho;
    const double dx = l1 + c + l2, dz = i.z() - o.z();
    const double z1 = o.z() + l1 / dx * dz;
    const double z2 = z1 + c / dx * dz;
    out.t1 = Eigen::Vector3d(t1x, t1y, z1);
    out.t2 = Eigen::Vector3d(t2x, t2y, z2);
    out.originDirection = (out.t1 - o).normalized();
    out.insertionDirection = (out.t2 - i).normalized();

    out.arc = rho;
    out.length = std::sqrt(dx * dx + dz * dz);
    return true;
}

double CylinderWrapStrap::computeGeometry()
{
    const Eigen::Vector3d oWorld = m_origin.world(), iWorld = m_insertion.world();
    // The cylinder's frame in the world.
    const Eigen::Quaterniond bodyQ =
        m_cylinderBody ? m_cylinderBody->orientation().normalized() : Eigen::Quaterniond::Identity();
    const Eigen::Vector3d bodyP = m_cylinderBody ? m_cylinderBody->position() : Eigen::Vector3d::Zero();
    const Eigen::Quaterniond q = bodyQ * m_orientation;
    const Eigen::Vector3d centre = bodyP + bodyQ * m_centre;
    // A negative radius mirrors the frame (y → −y), which turns the wrap the other way.
    const double mirror = m_radius < 0 ? -1.0 : 1.0;
    auto toCylinder = [&](const Eigen::Vector3d &w) {
        Eigen::Vector3d c = q.conjugate() * (w - centre);
        c.y() *= mirror;
        return c;
    };
    auto toWorldDirection = [&](Eigen::Vector3d c) {
        c.y() *= mirror;
        return Eigen::Vector3d(q * c);
    };
    auto toWorldPoint = [&](const Eigen::Vector3d &c) { return Eigen::Vector3d(centre + toWorldDirection(c)); };

    const Eigen::Vector3d o = toCylinder(oWorld), i = toCylinder(iWorld);
    Wrap w;
    m_path.clear();
    if (!wrap(o, i, std::abs(m_radius), w)) {
        // An end inside the cylinder: no force, the length is kept.
        m_wrapping = false;
        m_forcePoints[0] = {m_origin.body, oWorld, Eigen::Vector3d::Zero()};
        m_forcePoints[1] = {m_insertion.body, iWorld, Eigen::Vector3d::Zero()};
        m_forcePoints[2] = {m_cylinderBody, centre, Eigen::Vector3d::Zero()};
        m_forcePoints[3] = {m_cylinderBody, centre, Eigen::Vector3d::Zero()};
        m_path = {oWorld, iWorld};
        return m_lastLength;
    }
    m_wrapping = w.arc > 0;
    const Eigen::Vector3d uo = toWorldDirection(w.originDirection);
    const Eigen::Vector3d ui = toWorldDirection(w.insertionDirection);
    m_forcePoints[0] = {m_origin.body, oWorld, uo};
    m_forcePoints[1] = {m_insertion.body, iWorld, ui};
    m_frame = q;
    m_frameCentre = centre;
    m_t1 = w.t1;
    m_arc = w.arc;
    if (m_wrapping) {
        m_forcePoints[2] = {m_cylinderBody, toWorldPoint(w.t1), -uo};
        m_forcePoints[3] = {m_cylinderBody, toWorldPoint(w.t2), -ui};
        m_z1 = w.t1.z();
        m_z2 = w.t2.z();
        m_path = {oWorld, iWorld};
    } else {
        m_forcePoints[2] = {m_cylinderBody, centre, Eigen::Vector3d::Zero()};
        m_forcePoints[3] = {m_cylinderBody, centre, Eigen::Vector3d::Zero()};
        m_path = {oWorld, iWorld};
    }
    m_lastLength = w.length;
    return w.length;
}

const std::vector<Eigen::Vector3d> &CylinderWrapStrap::path() const
{
    m_drawnPath = m_path;
    if (!m_wrapping || m_path.size() != 2)
        return m_drawnPath;
    const double r = std::abs(m_radius), mirror = m_radius < 0 ? -1.0 : 1.0;
    m_drawnPath.assign(1, m_path[0]);
    const double arcStart = std::atan2(m_t1.y(), m_t1.x());
    for (int k = 0; k <= 16; ++k) {
        const double a = arcStart + m_arc * k / 16.0;
        const Eigen::Vector3d c(r * std::cos(a), mirror * r * std::sin(a),
                                m_z1 + (m_z2 - m_z1) * k / 16.0);
        m_drawnPath.push_back(m_frameCentre + m_frame * c);
    }
    m_drawnPath.push_back(m_path[1]);
    return m_drawnPath;
}

} // namespace gaitsym
