// SPDX-License-Identifier: GPL-3.0-or-later
// AssimpMeshReader: reads a mesh file with assimp into one indexed triangle list, vertices
// joined by exact position across all of the file's meshes. Built twice: into the run-time module
// libgaitsym-mesh.so that the command line loads when a model first reads a mesh, and linked
// directly into the desktop application, the tests and the fuzzers.
#include "MeshReader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <map>
#include <tuple>

namespace gaitsym {

bool readMeshWithAssimp(const std::string &path, const MeshLimits &limits, TriangleMesh &mesh,
                        std::string &error)
{
    // Triangulate polygons and apply the node transforms, so every mesh is in file coordinates.
    Assimp::Importer importer;
    const aiScene *scene = nullptr;
    try {
        scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                            aiProcess_PreTransformVertices);
    } catch (const std::exception &e) {
        error = "cannot read \"" + path + "\": " + e.what();
        return false;
    }
    if (!scene) {
        error = "cannot read \"" + path + "\": " + importer.GetErrorString();
        return false;
    }

    // Join vertices with exactly the same coordinates across all meshes of the file, so that
    // neighbouring triangles share vertex indices and edges can be matched.
    std::map<std::tuple<double, double, double>, int> index;
    std::int64_t vertexCount = 0, faceCount = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        vertexCount += scene->mMeshes[m]->mNumVertices;
        faceCount += scene->mMeshes[m]->mNumFaces;
    }
    if (vertexCount > limits.maxVertices || faceCount > limits.maxTriangles) {
        error = "\"" + path + "\" has " + std::to_string(vertexCount) + " vertices and " +
                std::to_string(faceCount) + " faces, more than the mesh limits of " +
                std::to_string(limits.maxVertices) + " vertices and " +
                std::to_string(limits.maxTriangles) + " triangles";
        return false;
    }
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh *am = scene->mMeshes[m];
        std::vector<int> joined(am->mNumVertices);
        for (unsigned i = 0; i < am->mNumVertices; ++i) {
            const aiVector3D &v = am->mVertices[i];
            const auto key = std::make_tuple(double(v.x), double(v.y), double(v.z));
            auto [it, inserted] = index.emplace(key, int(mesh.vertices.size()));
            if (inserted)
                mesh.vertices.emplace_back(v.x, v.y, v.z);
            joined[i] = it->second;
        }
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace &face = am->mFaces[f];
            if (face.mNumIndices != 3)
                continue; // points and lines have no volume
            mesh.triangles.push_back(
                {joined[face.mIndices[0]], joined[face.mIndices[1]], joined[face.mIndices[2]]});
        }
    }
    return true;
}

} // namespace gaitsym

#ifdef GAITSYM_MESH_MODULE
// The module's entry point, looked up by name (an unmangled symbol).
extern "C" __attribute__((visibility("default"))) bool
gaitsym_read_mesh(const std::string &path, const gaitsym::MeshLimits &limits,
                  gaitsym::TriangleMesh &mesh, std::string &error)
{
    return gaitsym::readMeshWithAssimp(path, limits, mesh, error);
}
#endif
