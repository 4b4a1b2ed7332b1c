// SPDX-License-Identifier: GPL-3.0-or-later
// Simplify: vertex clustering on a grid.
#include "Simplify.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <set>
#include <unordered_map>

namespace gaitsym::render {

SimpleMesh clusterVertices(const std::vector<Eigen::Vector3f> &vertices,
                           const std::vector<std::array<std::uint32_t, 3>> &triangles, int cells)
{
    SimpleMesh out;
    if (vertices.empty() || cells < 1)
        return out;
    Eigen::AlignedBox3f box;
    for (const auto &v : vertices)
        box.extend(v);
    const float cell = std::max(box.sizes().maxCoeff() / float(cells), 1e-9f);
    // Each vertex's cluster, numbered in order of first appearance.
    std::unordered_map<std::uint64_t, std::uint32_t> clusterOfCell;
    std::vector<std::uint32_t> cluster(vertices.size());
    std::vector<Eigen::Vector3f> sum;
    std::vector<int> count;
    for (size_t i = 0; i < vertices.size(); ++i) {
        const Eigen::Vector3f c = ((vertices[i] - box.min()) / cell).array().floor();
        const std::uint64_t key =
            (std::uint64_t(c.x()) << 42) | (std::uint64_t(c.y()) << 21) | std::uint64_t(c.z());
        const auto [found, added] = clusterOfCell.emplace(key, std::uint32_t(sum.size()));
        if (added) {
            sum.push_back(Eigen::Vector3f::Zero());
            count.push_back(0);
        }
        cluster[i] = found->second;
        sum[found->second] += vertices[i];
        ++count[found->second];
    }
    out.vertices.resize(sum.size());
    for (size_t k = 0; k < sum.size(); ++k)
        out.vertices[k] = sum[k] / float(count[k]);
    // Triangles that still have three corners, each once (by its corners turned to start at the
    // smallest, which keeps the winding).
    std::set<std::array<std::uint32_t, 3>> seen;
    for (const auto &t : triangles) {
        std::array<std::uint32_t, 3> c = {cluster[t[0]], cluster[t[1]], cluster[t[2]]};
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
            continue;
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        if (seen.insert(c).second)
            out.triangles.push_back(c);
    }
    return out;
}

} // namespace gaitsym::render
