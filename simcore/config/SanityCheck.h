// SPDX-License-Identifier: GPL-3.0-or-later
// SanityCheck: IOCONTROL SanityCheckLeft/Right/Axis, the left/right symmetry check of a model
// built side by side: mirrored pairs of bodies, joints, geoms and muscles must agree.
#pragma once

#include "ModelDescription.h"

namespace gaitsym {

// Pairs every BODY, JOINT, GEOM and MUSCLE whose ID contains model.sanityCheckLeft with the one
// whose ID has it replaced by model.sanityCheckRight, and compares them mirrored across
// model.sanityCheckAxis (x, y or z) in world coordinates at the start pose. Each difference
// larger than `tolerance` (absolute) is a warning in model.diagnostics; nothing else changes.
void checkLeftRightSymmetry(ModelDescription &model, double tolerance);

} // namespace gaitsym
