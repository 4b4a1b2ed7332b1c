// SPDX-License-Identifier: GPL-3.0-or-later
// Plausibility: named checks of a model's start that say what is implausible before a night of
// runs is wasted (a free-swinging knee, a 1,000 kg body with a pebble's inertia, a foot with no
// contact geom). They run in `gaitsym --check` and in the desktop application, never in a plain
// run: a batch evaluation pays nothing for them and reads no mesh for them.
#pragma once

#include "ModelDescription.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gaitsym {

// The lines between plausible and not; each is set by a command-line option (docs/cli.md).
struct PlausibilityLimits {
    // implausible-density: the solid ellipsoid with a body's mass and principal moments.
    double minDensity = 100, maxDensity = 20000; // kg/m^3
    // inertia-vs-mesh: the body's principal moments per unit mass against its mesh's. A bone
    // mesh is thinner than the limb segment it stands for (the shared chimpanzee's thighs and
    // arms differ by 9 about the long axis), while a wrong unit is a factor of 1,000 or more.
    double inertiaMeshFactor = 20;
    // anchor-far, attachment-far: a point's distance from a body's extent (mesh bounds, or the
    // inertia ellipsoid's box) in multiples of the body's largest half-extent.
    double anchorDistance = 1;
    double attachmentDistance = 1;
    // below-floor: how deep a contact geom may start below a floor plane, metres.
    double floorDepth = 0.01;
};

// The checks' names, as IgnoreWarnings and --ignore-warning take them.
const std::vector<std::string> &plausibilityCheckNames();
bool isPlausibilityCheckName(const std::string &name);
// The names in a list separated by spaces and/or commas, as IgnoreWarnings and
// --ignore-warning give them; the first unknown one in `unknown` (empty when all are known).
std::vector<std::string> checkNameList(const std::string &text, std::string &unknown);
// The checks' names separated by commas, for messages.
std::string checkNamesText();

// What the checks need besides the model and the limits.
struct PlausibilityInputs {
    std::vector<std::string> ignored; // --ignore-warning, besides IOCONTROL IgnoreWarnings
    std::string graphicsRoot;         // searched first for meshes, as for Density
    MeshLimits meshLimits;
    // Reads a mesh file, null when it cannot be used (empty: loadTriangleMesh); the desktop
    // application passes its mesh cache, so that the viewport's meshes are read once.
    std::function<std::shared_ptr<const TriangleMesh>(const std::string &path)> readMesh;
};

// Runs every check on the start pose and adds a warning per finding (a note for
// undriven-muscles) to `out`, each with Diagnostic::check set to the check's name. Checks named
// in model.ignoredWarnings or inputs.ignored are skipped. The meshes of bodies with a
// GraphicFile are read for inertia-vs-mesh and for the bodies' sizes; a mesh that cannot be
// read leaves the body to its inertia ellipsoid.
void checkPlausibility(const ModelDescription &model, const PlausibilityLimits &limits,
                       const PlausibilityInputs &inputs, DiagnosticList &out);

} // namespace gaitsym
