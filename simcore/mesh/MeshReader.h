// SPDX-License-Identifier: GPL-3.0-or-later
// MeshReader: the function that reads a mesh file's triangles. A plain command-line run reads no
// mesh, so assimp is not linked into it: the reader comes from the run-time module
// libgaitsym-mesh.so when a model first needs a mesh, unless a program links it in
// (LinkedMeshReader.cpp, which installs it at start-up).
#pragma once

#include "TriangleMesh.h"

#include <string>

namespace gaitsym {

using MeshReaderFunction = bool (*)(const std::string &path, const MeshLimits &limits,
                                    TriangleMesh &mesh, std::string &error);

// The run-time module's file name, in the modules' folder (io/RuntimeModule.h).
inline constexpr const char *kMeshModule = "libgaitsym-mesh.so";

// The reader in use: the installed one, or the module's (loaded on the first call). Null, with
// the reason in `error`, when the module cannot be loaded.
MeshReaderFunction meshReader(std::string &error);
void setMeshReader(MeshReaderFunction reader);

// assimp's reader (AssimpMeshReader.cpp): file coordinates, polygons triangulated.
bool readMeshWithAssimp(const std::string &path, const MeshLimits &limits, TriangleMesh &mesh,
                        std::string &error);

} // namespace gaitsym
