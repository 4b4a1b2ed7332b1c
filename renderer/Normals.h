// SPDX-License-Identifier: GPL-3.0-or-later
// Normals: per-vertex normals for smooth shading, averaged across the edges no sharper than a
// crease angle, so that a sphere is smooth and a box keeps its edges.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace gaitsym::render {

struct ShadedMesh {
    std::vector<Eigen::Vector3f> positions, normals; // one normal per position
    std::vector<std::uint32_t> indices;              // three per triangle, as given
};

// Each triangle corner's normal is the area-weighted sum of the normals of the triangles at
// its vertex that lie within creaseDegrees of the corner's own triangle; corners of one vertex
// with the same normal share one vertex of the result. A corner whose triangles have no area
// gets +Z.
ShadedMesh withSmoothNormals(const std::vector<Eigen::Vector3f> &vertices,
                             const std::vector<std::array<std::uint32_t, 3>> &triangles,
                             double creaseDegrees);

} // namespace gaitsym::render
