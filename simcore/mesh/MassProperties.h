// SPDX-License-Identifier: GPL-3.0-or-later
// MassProperties: exact mass, centre of mass and inertia of a closed triangle mesh of uniform
// density (divergence theorem, one signed tetrahedron per triangle), and the closedness check.
#pragma once

#include "TriangleMesh.h"

#include <Eigen/Core>

#include <string>

namespace gaitsym {

struct MassProperties {
    double volume = 0;
    double mass = 0;
    Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero();
    // About the centre of mass, in the mesh's axes; off-diagonals are -∫xy dm etc. (the
    // tensor as BODY MOI and ODE take it).
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// What is wrong with a mesh as a solid's surface; `closed()` when nothing is.
struct MeshClosure {
    size_t triangles = 0;           // after dropping degenerate ones
    size_t degenerateTriangles = 0; // a vertex repeated: no area, ignored
    size_t boundaryEdges = 0;       // used by one triangle only (a hole)
    size_t misorientedEdges = 0;    // shared by two triangles running the same way
    size_t unpairedEdges = 0;       // used by more than two triangles, not in opposite pairs
    // Used by 4, 6, ... triangles in opposite pairs: the surface touches itself along the edge
    // (two solids meeting at an edge). The volume is still well defined, so this is allowed.
    size_t pinchedEdges = 0;

    bool closed() const
    {
        return triangles > 0 && boundaryEdges == 0 && misorientedEdges == 0 &&
               unpairedEdges == 0;
    }
    // One sentence for a diagnostic, e.g. "12 edges are used by only one triangle (holes)".
    std::string describe() const;
};

// Every edge must be used by triangles in pairs that traverse it in opposite directions
// (exactly one pair on a simple closed surface).
MeshClosure checkClosure(const TriangleMesh &mesh);

// The mass properties at uniform density. The volume is negative when the mesh is wound
// clockwise seen from outside (inward normals).
MassProperties computeMassProperties(const TriangleMesh &mesh, double density);

} // namespace gaitsym
