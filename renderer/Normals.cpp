// SPDX-License-Identifier: GPL-3.0-or-later
// Normals: crease-angle vertex normals.
#include "Normals.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace gaitsym::render {

ShadedMesh withSmoothNormals(const std::vector<Eigen::Vector3f> &vertices,
                             const std::vector<std::array<std::uint32_t, 3>> &triangles,
                             double creaseDegrees)
{
    // Each triangle's normal, its length twice the triangle's area, and the unit one.
    std::vector<Eigen::Vector3f> weighted(triangles.size()), unit(triangles.size());
    for (size_t t = 0; t < triangles.size(); ++t) {
        const auto &[a, b, c] = triangles[t];
        weighted[t] = (vertices[b] - vertices[a]).cross(vertices[c] - vertices[a]);
        const float length = weighted[t].norm();
        unit[t] = length > 0 ? Eigen::Vector3f(weighted[t] / length) : Eigen::Vector3f::Zero();
    }
    // The triangles at each vertex, as offsets into one list.
    std::vector<std::uint32_t> start(vertices.size() + 1, 0), incident(3 * triangles.size());
    for (const auto &t : triangles)
        for (std::uint32_t v : t)
            ++start[v + 1];
    for (size_t v = 0; v < vertices.size(); ++v)
        start[v + 1] += start[v];
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t t = 0; t < triangles.size(); ++t)
        for (std::uint32_t v : triangles[t])
            incident[fill[v]++] = std::uint32_t(t);

    const float cosCrease = float(std::cos(creaseDegrees * std::numbers::pi / 180));
    ShadedMesh out;
    out.indices.reserve(3 * triangles.size());
    // The result's vertices made so far for each input vertex (usually one or a few).
    std::vector<std::vector<std::uint32_t>> made(vertices.size());
    for (size_t t = 0; t < triangles.size(); ++t)
        for (std::uint32_t v : triangles[t]) {
            Eigen::Vector3f sum = Eigen::Vector3f::Zero();
            for (std::uint32_t i = start[v]; i < start[v + 1]; ++i)
                if (unit[incident[i]].dot(unit[t]) >= cosCrease)
                    sum += weighted[incident[i]];
            const float length = sum.norm();
            const Eigen::Vector3f normal =
                length > 0 ? Eigen::Vector3f(sum / length) : Eigen::Vector3f::UnitZ();
            std::uint32_t index = 0;
            bool found = false;
            for (std::uint32_t m : made[v])
                if (out.normals[m].dot(normal) > 1 - 1e-6f) {
                    index = m;
                    found = true;
                    break;
                }
            if (!found) {
                index = std::uint32_t(out.positions.size());
                out.positions.push_back(vertices[v]);
                out.normals.push_back(normal);
                made[v].push_back(index);
            }
            out.indices.push_back(index);
        }
    return out;
}

} // namespace gaitsym::render
