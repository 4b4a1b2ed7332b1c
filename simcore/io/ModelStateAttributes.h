// SPDX-License-Identifier: GPL-3.0-or-later
// ModelStateAttributes: the values a model-state file writes for a body's place and mass,
// shared by the model-state writer and the window's "Use this pose as the start".
#pragma once

#include "config/ModelDescription.h"

#include <Eigen/Geometry>

#include <string>
#include <utility>
#include <vector>

namespace gaitsym {

using NamedValues = std::vector<std::pair<std::string, std::string>>;
using NumberText = std::string (*)(double);

// Mass, MOI (about the centre of mass), Density="-1" and, for a body whose mass properties were
// computed from its mesh (Density > 0), the mesh Offset that goes with them: what a body is
// written with so that it no longer depends on its mesh and may be placed anywhere.
NamedValues explicitMassAttributes(const BodyDescription &body, NumberText number);

// "World x y z" and "World w x y z": a BODY Position and Quaternion in world coordinates.
std::string worldPositionText(const Eigen::Vector3d &position, NumberText number);
std::string worldQuaternionText(const Eigen::Quaterniond &orientation, NumberText number);

} // namespace gaitsym
