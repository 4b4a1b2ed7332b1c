// SPDX-License-Identifier: GPL-3.0-or-later
// Mirror: the reflection of a model across the plane through the origin normal to world axis
// x, y or z (IOCONTROL SanityCheckAxis), for each kind of quantity a model holds. The left/right
// sanity check compares with it and the window's Mirror command writes with it.
#pragma once

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <utility>

namespace gaitsym {

// With M = diag(1, 1, 1) with -1 at the axis k: a point p goes to M p, a rotation R to M R M
// (a proper rotation again). A reflection reverses the sense of rotation:
// M R(a, θ) M = R(M a, −θ) = R(−M a, θ). So an angle measured about an axis that is mirrored as
// a point (a hinge axis written M a) changes sign, and its stops [lo, hi] become [−hi, −lo];
// a vector that itself carries a sense of rotation (an angular velocity, a wrapping cylinder's
// axis) is mirrored as −M v, and angles about it keep their sign.
class Mirror {
public:
    explicit Mirror(int axis = 1);
    // "x", "y" or "z" in either case; nothing for anything else.
    static std::optional<Mirror> fromAxisName(const std::string &name);

    int axis() const { return m_axis; }
    char axisName() const { return "xyz"[m_axis]; }
    const Eigen::Matrix3d &matrix() const { return m_matrix; }

    // Points and the vectors that move with them (directions, linear velocities, offsets):
    // coordinate k negated.
    Eigen::Vector3d point(const Eigen::Vector3d &p) const;
    // Vectors that carry a sense of rotation (angular velocities, wrapping cylinder axes): −M v,
    // the two coordinates other than k negated.
    Eigen::Vector3d axial(const Eigen::Vector3d &v) const;
    // M R M as a quaternion: w and the k component kept, the other two negated.
    Eigen::Quaterniond orientation(const Eigen::Quaterniond &q) const;
    // The orientation of a frame whose Z axis is axial (a wrapping cylinder's): M R M_z, a
    // rotation, so that the mirrored Z axis is −M (R e_z) and the frame stays right-handed.
    Eigen::Quaterniond axialZOrientation(const Eigen::Quaterniond &q) const;
    // M I M: the products of inertia that involve k negated, the moments kept.
    Eigen::Matrix3d inertia(const Eigen::Matrix3d &I) const;
    // An angle about an axis mirrored as a point: negated.
    double angle(double a) const { return -a; }
    // Stops [lo, hi] about an axis mirrored as a point: [−hi, −lo].
    std::pair<double, double> stops(double lo, double hi) const { return {-hi, -lo}; }
    // World bounds low ≤ p ≤ high: coordinate k becomes [−high_k, −low_k], the others stay.
    std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds(const Eigen::Vector3d &low,
                                                       const Eigen::Vector3d &high) const;
    // A mesh's scale factors drawn mirrored in the mirrored body's frame: factor k negated (the
    // triangles' winding must then be reversed, Clockwise flipped, to keep them facing out).
    Eigen::Vector3d meshScale(const Eigen::Vector3d &scale) const { return point(scale); }

private:
    int m_axis = 1;
    Eigen::Matrix3d m_matrix;
};

// `name` with every `left` replaced by `right` and every `right` by `left`, read from the start
// (so "LeftRight" becomes "RightLeft"). Unchanged when either is empty.
std::string mirrorName(const std::string &name, const std::string &left, const std::string &right);

} // namespace gaitsym
