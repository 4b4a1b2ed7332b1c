// SPDX-License-Identifier: GPL-3.0-or-later
// CylinderWrapStrap: GaitSym 2014's single-cylinder wrap. In the cylinder's frame each end's
// tangent point follows from the right triangle (distance d from the axis, radius r): the
// tangent length is d sin φ with φ = acos(r / d). The path leaves the origin anticlockwise about
// +Z, runs along the surface over the arc angle ρ = α2 − α1 (taken in [0, 2π)), and the height
// changes at a constant slope, so the wrapped length is √((l1 + r ρ + l2)² + Δz²). There is no
// wrap when ρ > π (the 180° limit) or ρ ≈ 0: the path is the straight line.
// Two computations of it:
// - GaitSym 2014's (the default): the frame by quaternions and the tangent points by angles, as
//   GaitSym 2014 computes them, and the cylinder's body takes −T (u_origin + u_insertion) on the
//   axis at the middle of the arc's height. Long runs are chaotic enough that rounding alone
//   moves their last digits, so this keeps GaitSym 2014's arithmetic as well as its formulas.
// - wrap-reaction: the cylinder's body takes the rope's pull at the two tangent points,
//   −T u_origin and −T u_insertion: the same net force, with the moment a frictionless rope
//   really exerts (the on-axis force is exact only for turns about lines along the axis). This
//   computation uses rotation matrices and finds the tangent points without trigonometry.
#include "CylinderWrapStrap.h"

#include <cmath>

namespace gaitsym {

namespace {

// The products with a frame, column by column: small vector expressions that the compiler
// inlines, where Eigen's general 3 × 3 product kernels stay out-of-line calls at -O2.
Eigen::Vector3d toWorld(const Eigen::Matrix3d &frame, const Eigen::Vector3d &c)
{
    return frame.col(0) * c.x() + frame.col(1) * c.y() + frame.col(2) * c.z();
}
Eigen::Vector3d fromWorld(const Eigen::Matrix3d &frame, const Eigen::Vector3d &w)
{
    return {frame.col(0).dot(w), frame.col(1).dot(w), frame.col(2).dot(w)};
}

} // namespace

CylinderWrapStrap::CylinderWrapStrap(std::string id, StrapAttachment origin,
                                     StrapAttachment insertion, Body *cylinderBody,
                                     const Eigen::Vector3d &centre,
                                     const Eigen::Quaterniond &orientation, double radius,
                                     Reaction reaction)
    : Strap(std::move(id)), m_origin(origin), m_insertion(insertion),
      m_cylinderBody(cylinderBody), m_centre(centre),
      m_orientation(orientation.normalized()), m_axes(m_orientation.toRotationMatrix()),
      m_radius(radius), m_reaction(reaction)
{
    if (m_radius < 0)
        m_axes.col(1) = -m_axes.col(1);
    // Origin, insertion, and one point (on the axis) or two (the tangent points) on the cylinder.
    m_forcePoints.resize(m_reaction == Reaction::OnAxis ? 3 : 4);
}

// The path that misses the cylinder: the straight line from o to i.
void CylinderWrapStrap::straightLine(const Eigen::Vector3d &o, const Eigen::Vector3d &i, Wrap &out)
{
    const Eigen::Vector3d line = i - o;
    out.length = line.norm();
    out.originDirection = line / out.length;
    out.insertionDirection = -out.originDirection;
    out.arc = 0;
}

bool CylinderWrapStrap::wrap(const Eigen::Vector3d &o, const Eigen::Vector3d &i, double r,
                             Wrap &out)
{
    // Squared distances from the axis: an end on or inside the cylinder has no wrap.
    const double rr = r * r;
    const double e1 = o.x() * o.x() + o.y() * o.y();
    const double e2 = i.x() * i.x() + i.y() * i.y();
    if (e1 <= rr || e2 <= rr)
        return false;
    // Tangent points: the direction to each end (u = o / d) turned by φ = acos(r / d),
    // anticlockwise for the origin and clockwise for the insertion. With cos φ = r / d and
    // sin φ = l / d, t = r (u cos φ ∓ u⊥ sin φ) = (r / d²)(r o ∓ l o⊥): no angle, one division.
    const double l1 = std::sqrt(e1 - rr), l2 = std::sqrt(e2 - rr);
    const double k1 = r / e1, k2 = r / e2;
    const double t1x = k1 * (r * o.x() - l1 * o.y()), t1y = k1 * (r * o.y() + l1 * o.x());
    const double t2x = k2 * (r * i.x() + l2 * i.y()), t2y = k2 * (r * i.y() - l2 * i.x());
    // The arc from t1 anticlockwise to t2 is over π exactly when t1 × t2 < 0, and 0 when the
    // two coincide: the straight line, with no angle to compute. Opposite points (a cross
    // product of ±0) are half a turn apart, hence the absolute value.
    const double cross = t1x * t2y - t1y * t2x, dot = t1x * t2x + t1y * t2y;
    const double rho =
        cross < 0 || (cross == 0 && dot >= 0) ? 0 : std::atan2(std::abs(cross), dot);
    if (rho < 1e-10) {
        straightLine(o, i, out);
        return true;
    }
    const double c = r * rho;
    const double dx = l1 + c + l2, dz = i.z() - o.z();
    const double slope = dz / dx;
    const double z1 = o.z() + l1 * slope;
    const double z2 = z1 + c * slope;
    out.t1 = Eigen::Vector3d(t1x, t1y, z1);
    out.t2 = Eigen::Vector3d(t2x, t2y, z2);
    const Eigen::Vector3d a = out.t1 - o, b = out.t2 - i;
    out.originDirection = a * (1 / a.norm());
    out.insertionDirection = b * (1 / b.norm());
    out.arc = rho;
    out.length = std::sqrt(dx * dx + dz * dz);
    return true;
}

bool CylinderWrapStrap::wrapByAngles(const Eigen::Vector3d &o, const Eigen::Vector3d &i, double r,
                                     Wrap &out)
{
    const double d1 = std::hypot(o.x(), o.y());
    const double d2 = std::hypot(i.x(), i.y());
    if (d1 <= r || d2 <= r)
        return false;
    const double phi1 = std::acos(r / d1), phi2 = std::acos(r / d2);
    const double l1 = d1 * std::sin(phi1), l2 = d2 * std::sin(phi2);
    const double alpha1 = std::atan2(o.y(), o.x()) + phi1;
    const double alpha2 = std::atan2(i.y(), i.x()) - phi2;
    double rho = alpha2 - alpha1;
    while (rho < 0)
        rho += 2 * M_PI;
    while (rho > 2 * M_PI)
        rho -= 2 * M_PI;
    if (rho > M_PI || rho < 1e-10) {
        straightLine(o, i, out);
        return true;
    }
    const double c = r * rho;
    const double dx = l1 + c + l2, dz = i.z() - o.z();
    const double z1 = o.z() + l1 / dx * dz;
    const double z2 = z1 + c / dx * dz;
    out.t1 = Eigen::Vector3d(r * std::cos(alpha1), r * std::sin(alpha1), z1);
    out.t2 = Eigen::Vector3d(r * std::cos(alpha2), r * std::sin(alpha2), z2);
    out.originDirection = (out.t1 - o).normalized();
    out.insertionDirection = (out.t2 - i).normalized();
    out.arc = rho;
    out.length = std::sqrt(dx * dx + dz * dz);
    return true;
}

void CylinderWrapStrap::cylinderAtRest(const Eigen::Vector3d &centre)
{
    // The cylinder's rows at its centre with no force: the path does not touch it.
    for (size_t k = 2; k < m_forcePoints.size(); ++k)
        m_forcePoints[k] = {m_cylinderBody, centre, Eigen::Vector3d::Zero()};
}

double CylinderWrapStrap::endInside(const Eigen::Vector3d &oWorld, const Eigen::Vector3d &iWorld,
                                    const Eigen::Vector3d &centre)
{
    // An end inside the cylinder: no force, the length is kept.
    m_wrapping = false;
    m_forcePoints[0] = {m_origin.body, oWorld, Eigen::Vector3d::Zero()};
    m_forcePoints[1] = {m_insertion.body, iWorld, Eigen::Vector3d::Zero()};
    cylinderAtRest(centre);
    return m_lastLength;
}

void CylinderWrapStrap::keepArc(const Eigen::Matrix3d &frame, const Eigen::Vector3d &centre,
                                const Wrap &w)
{
    // What path() needs to draw the arc: the cylinder frame in the world and the arc in it.
    m_frame = frame;
    m_frameCentre = centre;
    m_t1 = w.t1;
    m_arc = w.arc;
    m_z1 = w.t1.z();
    m_z2 = w.t2.z();
}

double CylinderWrapStrap::computeGeometry()
{
    return m_reaction == Reaction::OnAxis ? computeAsGaitSym2014() : computeWithTangentReaction();
}

double CylinderWrapStrap::computeAsGaitSym2014()
{
    const Eigen::Vector3d oWorld = m_origin.world(), iWorld = m_insertion.world();
    m_path = {oWorld, iWorld};
    // The cylinder's frame in the world; a negative radius mirrors it (y → −y), which turns the
    // wrap the other way.
    const Eigen::Quaterniond bodyQ = m_cylinderBody ? m_cylinderBody->orientation().normalized()
                                                    : Eigen::Quaterniond::Identity();
    const Eigen::Vector3d bodyP =
        m_cylinderBody ? m_cylinderBody->position() : Eigen::Vector3d::Zero();
    const Eigen::Quaterniond q = bodyQ * m_orientation;
    const Eigen::Vector3d centre = bodyP + bodyQ * m_centre;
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
    Wrap w;
    if (!wrapByAngles(toCylinder(oWorld), toCylinder(iWorld), std::abs(m_radius), w)) {
        return endInside(oWorld, iWorld, centre);
    }
    m_wrapping = w.arc > 0;
    m_lastLength = w.length;
    const Eigen::Vector3d uo = toWorldDirection(w.originDirection);
    const Eigen::Vector3d ui = toWorldDirection(w.insertionDirection);
    m_forcePoints[0] = {m_origin.body, oWorld, uo};
    m_forcePoints[1] = {m_insertion.body, iWorld, ui};
    if (!m_wrapping) {
        cylinderAtRest(centre);
        return w.length;
    }
    const Eigen::Vector3d onAxis(0, 0, 0.5 * (w.t1.z() + w.t2.z()));
    m_forcePoints[2] = {m_cylinderBody, Eigen::Vector3d(centre + toWorldDirection(onAxis)),
                        -(uo + ui)};
    // The drawn arc, in the mirrored frame's terms.
    Eigen::Matrix3d frame = q.toRotationMatrix();
    frame.col(1) *= mirror;
    keepArc(frame, centre, w);
    return w.length;
}

double CylinderWrapStrap::computeWithTangentReaction()
{
    const Eigen::Vector3d oWorld = m_origin.world(), iWorld = m_insertion.world();
    m_path = {oWorld, iWorld};
    // The cylinder's frame in the world, its Y axis mirrored for a negative radius (which turns
    // the wrap the other way): the columns of frame are the frame's axes in world coordinates.
    Eigen::Matrix3d frame = m_axes;
    Eigen::Vector3d centre = m_centre;
    if (m_cylinderBody) {
        const Eigen::Matrix3d body = m_cylinderBody->rotation();
        for (int k = 0; k < 3; ++k)
            frame.col(k) = toWorld(body, m_axes.col(k));
        centre = m_cylinderBody->position() + toWorld(body, m_centre);
    }
    const Eigen::Vector3d o = fromWorld(frame, oWorld - centre);
    const Eigen::Vector3d i = fromWorld(frame, iWorld - centre);
    Wrap w;
    if (!wrap(o, i, std::abs(m_radius), w)) {
        return endInside(oWorld, iWorld, centre);
    }
    m_wrapping = w.arc > 0;
    m_lastLength = w.length;
    if (!m_wrapping) {
        const Eigen::Vector3d uo = toWorld(frame, w.originDirection);
        m_forcePoints[0] = {m_origin.body, oWorld, uo};
        m_forcePoints[1] = {m_insertion.body, iWorld, -uo};
        cylinderAtRest(centre);
        return w.length;
    }
    const Eigen::Vector3d uo = toWorld(frame, w.originDirection);
    const Eigen::Vector3d ui = toWorld(frame, w.insertionDirection);
    m_forcePoints[0] = {m_origin.body, oWorld, uo};
    m_forcePoints[1] = {m_insertion.body, iWorld, ui};
    m_forcePoints[2] = {m_cylinderBody, Eigen::Vector3d(centre + toWorld(frame, w.t1)), -uo};
    m_forcePoints[3] = {m_cylinderBody, Eigen::Vector3d(centre + toWorld(frame, w.t2)), -ui};
    keepArc(frame, centre, w);
    return w.length;
}

const std::vector<Eigen::Vector3d> &CylinderWrapStrap::path() const
{
    m_drawnPath = m_path;
    if (!m_wrapping || m_path.size() != 2)
        return m_drawnPath;
    const double r = std::abs(m_radius);
    m_drawnPath.assign(1, m_path[0]);
    const double arcStart = std::atan2(m_t1.y(), m_t1.x());
    for (int k = 0; k <= 16; ++k) {
        const double a = arcStart + m_arc * k / 16.0;
        const Eigen::Vector3d c(r * std::cos(a), r * std::sin(a), m_z1 + (m_z2 - m_z1) * k / 16.0);
        m_drawnPath.push_back(m_frameCentre + m_frame * c);
    }
    m_drawnPath.push_back(m_path[1]);
    return m_drawnPath;
}

} // namespace gaitsym
