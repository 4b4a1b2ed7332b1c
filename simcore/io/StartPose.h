// SPDX-License-Identifier: GPL-3.0-or-later
// StartPose: a pose (sim/Posing.h) made the model's start, as edits of its text: the moved
// bodies' Position and Quaternion in world coordinates (a body whose mass came from its mesh is
// written with the computed values and Density="-1" first, as the model-state writer does),
// each posed hinge's StartAngleReference and slider's StartDistanceReference, and every point,
// direction and orientation of a joint, geom, muscle, marker or reporter whose frame the pose
// moved relative to the body it rides with, rewritten in the frame it was written in.
#pragma once

#include "config/ModelReferences.h"
#include "sim/Posing.h"

#include <string>
#include <vector>

namespace gaitsym {

struct StartPoseEdits {
    // Not overlapping, in text order; ranges in the text's UTF-16 units.
    std::vector<TextReplacement> edits;
    std::string text;                 // the model text with the edits made
    std::vector<std::string> changed; // the elements changed, "BODY Shank", in file order
    std::string problem;              // not empty: nothing can be done, and why
};

// The edits that make `values` (one per pose.coordinates()) the start of the model in `text`,
// the text pose.model() was parsed from (with no errors).
StartPoseEdits startPoseEdits(const std::string &text, const PoseModel &pose,
                              const std::vector<double> &values);

} // namespace gaitsym
