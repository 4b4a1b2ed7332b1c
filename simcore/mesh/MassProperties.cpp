// SPDX-License-Identifier: GPL-3.0-or-later
// MassProperties: volume integrals of a closed triangle mesh by the divergence theorem. Each
// triangle with the reference point forms a signed tetrahedron whose volume, first moment and
// second-moment (covariance) matrix are exact polynomials of its vertices (Tonon 2004, J. Math.
// Stat. 1(1):8-11, eq. 2 in matrix form); summed, they give the solid's integrals, as
// Mirtich's method (J. Graphics Tools 1(2):31-50, 1996) does.
#include "MassProperties.h"

#include <Eigen/LU>

#include <algorithm>
#include <map>
#include <utility>

namespace gaitsym {

std::string MeshClosure::describe() const
{
    std::vector<std::string> parts;
    if (triangles == 0)
        parts.push_back("it has no triangles");
    if (boundaryEdges)
        parts.push_back(std::to_string(boundaryEdges) +
                        " edge(s) belong to only one triangle (holes)");
    if (unpairedEdges)
        parts.push_back(std::to_string(unpairedEdges) +
                        " edge(s) belong to more than two triangles that do not pair up in "
                        "opposite directions");
    if (misorientedEdges)
        parts.push_back(std::to_string(misorientedEdges) +
                        " edge(s) are shared by triangles wound the same way round (mixed "
                        "winding)");
    std::string s;
    for (size_t i = 0; i < parts.size(); ++i)
        s += (i ? "; " : "") + parts[i];
    return s;
}

MeshClosure checkClosure(const TriangleMesh &mesh)
{
    // For each undirected edge: how many triangles run along it low->high and high->low.
    MeshClosure result;
    std::map<std::pair<int, int>, std::pair<int, int>> edges;
    for (const auto &t : mesh.triangles) {
        if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
            ++result.degenerateTriangles;
            continue;
        }
        ++result.triangles;
        for (int e = 0; e < 3; ++e) {
            const int a = t[e], b = t[(e + 1) % 3];
            auto &count = edges[{std::min(a, b), std::max(a, b)}];
            if (a < b)
                ++count.first;
            else
                ++count.second;
        }
    }
    for (const auto &[edge, count] : edges) {
        const int uses = count.first + count.second;
        if (uses == 1)
            ++result.boundaryEdges;
        else if (uses == 2 && count.first != 1)
            ++result.misorientedEdges;
        else if (uses > 2 && count.first != count.second)
            ++result.unpairedEdges;
        else if (uses > 2)
            ++result.pinchedEdges;
    }
    return result;
}

MassProperties computeMassProperties(const TriangleMesh &mesh, double density)
{
    MassProperties result;
    if (mesh.vertices.empty())
        return result;
    // Integrate about the mean vertex rather than the file origin, to keep round-off small
    // for a mesh far from the origin.
    Eigen::Vector3d reference = Eigen::Vector3d::Zero();
    for (const auto &v : mesh.vertices)
        reference += v;
    reference /= double(mesh.vertices.size());

    // The canonical tetrahedron (0, e1, e2, e3) has ∫ x xᵀ dV = (1/120) [[2,1,1],[1,2,1],[1,1,2]];
    // the tetrahedron (0, a, b, c) maps onto it by A = [a b c], with dV scaled by det A.
    Eigen::Matrix3d canonical;
    canonical << 2, 1, 1, 1, 2, 1, 1, 1, 2;
    canonical /= 120.0;
    double volume = 0;
    Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero();
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto &t : mesh.triangles) {
        Eigen::Matrix3d A;
        A.col(0) = mesh.vertices[t[0]] - reference;
        A.col(1) = mesh.vertices[t[1]] - reference;
        A.col(2) = mesh.vertices[t[2]] - reference;
        const double det = A.determinant();
        volume += det / 6.0;
        firstMoment += det / 24.0 * (A.col(0) + A.col(1) + A.col(2));
        covariance += det * A * canonical * A.transpose();
    }
    result.volume = volume;
    result.mass = density * volume;
    if (volume == 0)
        return result;
    const Eigen::Vector3d centroid = firstMoment / volume;
    result.centreOfMass = reference + centroid;
    // Move the second moments to the centroid, then I = tr(C) 1 - C.
    const Eigen::Matrix3d central = covariance - volume * centroid * centroid.transpose();
    result.inertia = density * (central.trace() * Eigen::Matrix3d::Identity() - central);
    return result;
}

} // namespace gaitsym
