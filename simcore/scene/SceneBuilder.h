// SPDX-License-Identifier: GPL-3.0-or-later
// SceneBuilder: makes Scene snapshots of a running Simulation. It loads each BODY's
// GraphicFile once (through simcore/mesh), applies Scale, Offset and Clockwise, and reports a
// mesh it cannot use as a located warning, drawing a placeholder box in its place.
#pragma once

#include "config/Diagnostics.h"
#include "mesh/TriangleMesh.h"
#include "scene/Scene.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gaitsym {

class Simulation;

// Meshes read from files, kept by resolved path so that a file used by several bodies, or by
// several loads of the same model, is read once.
class MeshCache {
public:
    struct Entry {
        std::shared_ptr<const TriangleMesh> mesh; // null when the file could not be used
        std::string error;
    };
    const Entry &load(const std::string &path, const MeshLimits &limits);
    size_t size() const { return m_entries.size(); }

private:
    std::map<std::string, Entry> m_entries;
};

struct SceneBuilderOptions {
    std::string graphicsRoot; // -g: searched first for GraphicFile meshes
    MeshLimits meshLimits;
    bool loadMeshes = true; // false: every body is drawn as its placeholder box
};

class SceneBuilder {
public:
    // Loads the meshes of the simulation's bodies. The simulation must outlive the builder.
    SceneBuilder(Simulation &simulation, const SceneBuilderOptions &options,
                 MeshCache *cache = nullptr);

    // Warnings about meshes that could not be found or read.
    const DiagnosticList &diagnostics() const { return m_diagnostics; }
    // The state of the simulation now (the paths of idle straps are brought up to date first).
    scene::Scene build();

private:
    Simulation &m_simulation;
    DiagnosticList m_diagnostics;
    std::vector<std::shared_ptr<const scene::Mesh>> m_bodyMeshes; // per body, in bodies() order
    std::vector<Eigen::Vector3d> m_placeholderSizes;
    std::vector<Eigen::Vector3d> m_floatingHingeLocal; // anchor in body1's frame, per joint
};

// Turns a triangle mesh into the drawable form (float vertices, bounds).
std::shared_ptr<scene::Mesh> makeSceneMesh(const TriangleMesh &mesh, const std::string &file);

} // namespace gaitsym
