// SPDX-License-Identifier: GPL-3.0-or-later
// TriangleMesh: an indexed triangle mesh read from a file with assimp (OBJ, STL, PLY, ...),
// with identical vertices joined so that edges can be matched, and the path search for meshes.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

// Limits on what a mesh file may hold, so that a hostile or mistaken file cannot exhaust
// memory: the file is refused before reading when too large, or after reading when it has too
// many vertices or triangles.
struct MeshLimits {
    std::int64_t maxFileBytes = 512LL * 1024 * 1024;
    std::int64_t maxVertices = 10000000;
    std::int64_t maxTriangles = 20000000;
};

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles; // anticlockwise seen from outside

    // Multiplies every vertex by the scale, component by component.
    void scale(const Eigen::Vector3d &factors);
    // Reverses the winding of every triangle.
    void reverseWinding();
    void translate(const Eigen::Vector3d &offset);
};

// Reads a mesh file. On failure returns nothing and says why in `error`.
std::optional<TriangleMesh> loadTriangleMesh(const std::string &path, const MeshLimits &limits,
                                             std::string &error);

// Finds a mesh file: an absolute path as given; otherwise in graphicsRoot (when not empty),
// then in modelFolder, then in the working folder. Returns the first that exists, or nothing
// (with the places tried in `tried`).
std::optional<std::string> resolveMeshPath(const std::string &file, const std::string &graphicsRoot,
                                           const std::string &modelFolder,
                                           std::vector<std::string> *tried = nullptr);

} // namespace gaitsym
