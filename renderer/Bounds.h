// Bounds: where a scene's drawn things are, in world coordinates. The desktop window's Frame
// the Model aims the camera with it; a default camera for pictures can use it the same way.
#pragma once

#include "RenderStyle.h"
#include "scene/Scene.h"

#include <Eigen/Geometry>

namespace gaitsym::render {

// The axis-aligned box holding every body as the style draws it (each mesh vertex moved by its
// body's pose, or the corners of the placeholder box when a body has no mesh or meshes are
// hidden) and every geom (spheres, capsules with their caps, boxes' corners). Hidden bodies or
// geoms are left out; an empty box when nothing is drawn.
Eigen::AlignedBox3d sceneBounds(const scene::Scene &scene, const RenderStyle &style);

} // namespace gaitsym::render
