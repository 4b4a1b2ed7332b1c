// SPDX-License-Identifier: GPL-3.0-or-later
// Simplify: a coarse copy of a mesh by vertex clustering, for what needs only its outline
// (the shadows on the floor), so that a software rasteriser draws a big mesh's shadow for a
// fraction of the mesh's cost.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace gaitsym::render {

struct SimpleMesh {
    std::vector<Eigen::Vector3f> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

// The vertices snapped together in cubes of `cells` to the longest side of the mesh's box, each
// cluster at the mean of its vertices; triangles left with fewer than three corners dropped,
// and repeats of one triangle kept once. Winding is kept.
SimpleMesh clusterVertices(const std::vector<Eigen::Vector3f> &vertices,
                           const std::vector<std::array<std::uint32_t, 3>> &triangles, int cells);

} // namespace gaitsym::render
