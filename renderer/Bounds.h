// SPDX-License-Identifier: GPL-3.0-or-later
// Bounds: where a scene's drawn things are, in world coordinates, and the camera that frames
// them: the desktop window's Frame the Model and the command line's default camera both use it.
#pragma once

#include "Camera.h"
#include "RenderStyle.h"
#include "scene/Scene.h"

#include <Eigen/Geometry>

namespace gaitsym::render {

// The axis-aligned box holding every body as the style draws it (each mesh vertex moved by its
// body's pose, or the corners of the placeholder box when a body has no mesh or meshes are
// hidden) and every geom (spheres, capsules with their caps, boxes' corners). Bodies or geoms
// the style hides (its show flags, its hidden elements) are left out; an empty box when nothing
// is drawn.
Eigen::AlignedBox3d sceneBounds(const scene::Scene &scene, const RenderStyle &style);

// The share of the picture's height (or width) a framed box spans where it is tightest: a
// margin of 7.5% of the picture on each side.
inline constexpr double kFramingFill = 0.85;

// The distance from camera.target at which, looking from the camera's direction with its
// field of view, every corner of the box lies inside the middle `fill` of a picture of this
// aspect (width / height), across and up, and touches that limit on at least one side.
double framingDistance(const Camera &camera, const Eigen::AlignedBox3d &box, double aspect,
                       double fill = kFramingFill);

// Aims the camera at the box's centre from its present direction at the framing distance, with
// near and far clips that keep the box and the floor around it. An empty box changes nothing.
void frameBox(Camera &camera, const Eigen::AlignedBox3d &box, double aspect,
              double fill = kFramingFill);

} // namespace gaitsym::render
