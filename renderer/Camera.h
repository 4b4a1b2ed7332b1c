// SPDX-License-Identifier: GPL-3.0-or-later
// Camera: where the viewer stands and what it sees, in GaitSym 2014's terms (field of view,
// distance from the centre of interest) plus azimuth and elevation, and the projection that
// the renderer and the tests share.
#pragma once

#include "scene/Scene.h"

#include <Eigen/Geometry>

#include <vector>

namespace gaitsym::render {

enum class Tracking {
    None,
    FollowX, // the target's X follows the tracked body's X (GaitSym 2014's tracking)
    Follow   // the target is the tracked body's centre of mass
};

struct Camera {
    double fieldOfViewDegrees = 5; // vertical, as gluPerspective
    double distance = 50;          // from the eye to the target
    // Azimuth 0 looks along +X's left side (eye on −Y, looking along +Y: GaitSym 2014's
    // default side view); 90 looks from the front (eye on +X). Elevation raises the eye;
    // 90 looks straight down.
    double azimuthDegrees = 0;
    double elevationDegrees = 0;
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    double nearClip = 1, farClip = 100;
    bool yUp = false;
    Tracking tracking = Tracking::None;
    double trackingOffset = 0; // added to the tracked X (GaitSym 2014's TrackingOffset)

    Eigen::Vector3d eye() const;
    Eigen::Vector3d up() const;
    Eigen::Matrix4d view() const;
    Eigen::Matrix4d projection(double aspect) const;
    // Window coordinates of a world point for an image of width × height pixels: x to the
    // right and y down from the top-left corner, pixel centres at half integers.
    Eigen::Vector2d project(const Eigen::Vector3d &world, int width, int height) const;

    // The camera with its target moved as the tracking mode asks for this scene.
    Camera tracked(const scene::Scene &scene) const;
};

// Presets: GaitSym 2014's Front, Right and Top views (keeping distance and target).
void setFrontView(Camera &camera);
void setRightView(Camera &camera);
void setTopView(Camera &camera);

// GaitSym 2014's ViewControlWidget presets: 114 directions from the target to the eye, in
// Z-up coordinates: 7 latitude rings 22.5° apart (−67.5° to 67.5°) of 16 azimuths each, and
// the two poles.
const std::vector<Eigen::Vector3d> &viewPresetDirections();
// The preset nearest to a direction (any length but zero).
Eigen::Vector3d nearestViewPreset(const Eigen::Vector3d &direction);
// Puts the eye in a direction from the target (Z-up coordinates, as the presets), keeping
// distance and target; looking straight down or up, the image's up is +Y (azimuth 0).
void setViewFrom(Camera &camera, const Eigen::Vector3d &direction);
// The eye's unit direction from the target in the same Z-up terms (setViewFrom's inverse).
Eigen::Vector3d viewDirection(const Camera &camera);

} // namespace gaitsym::render
