// SPDX-License-Identifier: GPL-3.0-or-later
// TriangleMesh: reading meshes (checked for size here, read by the mesh reader: assimp, linked
// in or loaded from its run-time module when first needed), and finding mesh files on disk.
#include "TriangleMesh.h"

#include "MeshReader.h"
#include "io/RuntimeModule.h"

#include <filesystem>
#include <system_error>

namespace gaitsym {

namespace {

MeshReaderFunction &installedReader()
{
    static MeshReaderFunction reader = nullptr;
    return reader;
}

} // namespace

void setMeshReader(MeshReaderFunction reader)
{
    installedReader() = reader;
}

MeshReaderFunction meshReader(std::string &error)
{
    MeshReaderFunction &reader = installedReader();
    if (!reader) {
        std::string why;
        reader = reinterpret_cast<MeshReaderFunction>(
            loadModuleSymbol(kMeshModule, "gaitsym_read_mesh", why));
        if (!reader)
            error = "reading meshes is not available: " + why;
    }
    return reader;
}

void TriangleMesh::scale(const Eigen::Vector3d &factors)
{
    for (auto &v : vertices)
        v = v.cwiseProduct(factors);
}

void TriangleMesh::reverseWinding()
{
    for (auto &t : triangles)
        std::swap(t[1], t[2]);
}

void TriangleMesh::translate(const Eigen::Vector3d &offset)
{
    for (auto &v : vertices)
        v += offset;
}

std::optional<TriangleMesh> loadTriangleMesh(const std::string &path, const MeshLimits &limits,
                                             std::string &error)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        error = "\"" + path + "\" is not a readable file";
        return std::nullopt;
    }
    const auto bytes = fs::file_size(path, ec);
    if (ec) {
        error = "cannot read the size of \"" + path + "\": " + ec.message();
        return std::nullopt;
    }
    if (static_cast<std::int64_t>(bytes) > limits.maxFileBytes) {
        error = "\"" + path + "\" is " + std::to_string(bytes) +
                " bytes, more than the mesh file limit of " + std::to_string(limits.maxFileBytes);
        return std::nullopt;
    }

    const MeshReaderFunction read = meshReader(error);
    TriangleMesh mesh;
    if (!read || !read(path, limits, mesh, error))
        return std::nullopt;
    return mesh;
}

std::optional<std::string> resolveMeshPath(const std::string &file, const std::string &graphicsRoot,
                                           const std::string &modelFolder,
                                           std::vector<std::string> *tried)
{
    namespace fs = std::filesystem;
    std::vector<fs::path> candidates;
    const fs::path given(file);
    if (given.is_absolute()) {
        candidates.push_back(given);
    } else {
        if (!graphicsRoot.empty())
            candidates.push_back(fs::path(graphicsRoot) / given);
        if (!modelFolder.empty())
            candidates.push_back(fs::path(modelFolder) / given);
        candidates.push_back(given);
    }
    for (const auto &c : candidates) {
        std::error_code ec;
        if (fs::is_regular_file(c, ec))
            return c.string();
        if (tried)
            tried->push_back(c.string());
    }
    return std::nullopt;
}

} // namespace gaitsym
