// SPDX-License-Identifier: GPL-3.0-or-later
// RenderStyle: what is drawn, and in which colours, sizes and light. The defaults are the
// publication look (smooth shading, a key and a fill light, shadows on the floor, a sky);
// gaitsym2014() gives GaitSym 2014's look (behaviour notes 5.3 and 5.4), with a floor and
// translucent geoms added.
#pragma once

#include <Eigen/Core>

#include <array>
#include <compare>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace gaitsym::scene {
enum class MarkerKind; // scene/Scene.h
}

namespace gaitsym::render {

struct Colour {
    float r = 0, g = 0, b = 0, a = 1;
    static constexpr Colour rgb(int r, int g, int b, int a = 255)
    {
        return {r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f};
    }
};

// A directional light: the direction towards it in Z-up coordinates (turned with the axes
// when Y is up), and its ambient, diffuse and specular intensities per channel.
struct Light {
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
    Eigen::Vector3f ambient = Eigen::Vector3f::Zero(), diffuse = Eigen::Vector3f::Zero(),
                    specular = Eigen::Vector3f::Zero();
};

// How much of the object's colour each part of the light brings back (fixed-function terms).
struct Material {
    float ambient = 0.2f, diffuse = 0.8f, specular = 0.3f, shininess = 20;
};

enum class Shading {
    Flat,  // one normal per triangle, from the fragment's derivatives (GaitSym 2014)
    Smooth // per-vertex normals averaged across edges sharper than creaseAngleDegrees
};

// A key light (front left, high: it casts the shadows), a fill from the other side and a
// little ambient.
std::vector<Light> keyAndFillLights();
// GaitSym 2014's four coloured lights (behaviour notes 5.4).
std::vector<Light> gaitsym2014Lights();

// One element of a Scene: the list it is drawn from and its ID (IDs are unique within a kind,
// not across kinds). Reporters, markers and data targets all sit in Scene::markers and are told
// apart by their MarkerKind.
enum class ElementKind { Body, Geom, Muscle, Joint, Reporter, DataTarget, Marker };

struct ElementKey {
    ElementKind kind = ElementKind::Body;
    std::string id;
    auto operator<=>(const ElementKey &) const = default;
};

// The kind of element a Scene marker is drawn for.
ElementKind elementKind(scene::MarkerKind kind);

struct RenderStyle {
    Colour background = Colour::rgb(255, 255, 255); // behind everything when there is no sky
    Colour environment = Colour::rgb(0, 255, 255);
    Colour body = Colour::rgb(232, 222, 200); // ivory, as bone
    Colour joint = Colour::rgb(0, 0, 255);
    Colour geom = Colour::rgb(255, 255, 0, 128);
    Colour geomForce = Colour::rgb(255, 255, 0);
    Colour strap = Colour::rgb(255, 0, 0);
    Colour strapForce = Colour::rgb(255, 0, 0);
    Colour strapCylinder = Colour::rgb(255, 0, 255, 96);
    Colour reporter = Colour::rgb(255, 128, 0);
    Colour dataTarget = Colour::rgb(255, 0, 128);
    Colour floor = Colour::rgb(205, 205, 200);
    Colour floorGrid = Colour::rgb(120, 120, 120);
    Colour cursor = Colour::rgb(255, 255, 255);
    Colour selection = Colour::rgb(255, 140, 0); // the selected element, in place of its own
    Colour skyZenith = Colour::rgb(96, 140, 196);
    Colour skyHorizon = Colour::rgb(222, 230, 238);

    double environmentAxisSize = 1;
    double bodyAxisSize = 0.1;
    double jointAxisSize = 0.05;
    double geomForceScale = 0.00001, geomForceRadius = 0.01;
    double strapRadius = 0.005, strapForceRadius = 0.01, strapForceScale = 0.00001;
    double strapCylinderLength = 0.04;
    double reporterRadius = 0.005;
    double dataTargetRadius = 0.005;
    double gridSpacing = 1; // floor grid lines, metres
    // The grid fades out between these multiples of the camera distance from the point of the
    // floor under the target, and the floor into the sky's horizon colour (with a sky); zero:
    // no fading.
    double gridFadeStart = 1.5, gridFadeEnd = 6;
    double cursorRadius = 0.005;

    Shading shading = Shading::Smooth;
    double creaseAngleDegrees = 40; // edges sharper than this stay hard in smooth shading
    std::vector<Light> lights = keyAndFillLights(); // at most four; the first casts shadows
    Material material{0.3f, 0.85f, 0.15f, 24};
    bool shadows = true;       // the first light's shadows on the floor
    double shadowStrength = 1; // the share of the first light's diffuse the shadow takes away
    bool sky = true;           // a gradient from skyHorizon to skyZenith instead of background

    bool showBodies = true;
    bool showMeshes = true; // false: bodies as their placeholder boxes
    bool showBodyAxes = true;
    bool showGeoms = true;
    bool showMuscles = true;
    bool showMuscleForces = false;
    bool showWrapCylinders = true;
    bool showJoints = true;
    bool showReporters = true;
    bool showContacts = true; // contact points; forces with showContactForces
    bool showContactForces = false;
    bool showFloor = true;
    bool showAxes = true;
    bool activationColours = true;
    bool wireframe = false;
    int samples = 4; // multisampling, offscreen
    // The desktop viewport's 3D cursor, a sphere of cursorRadius: drawn when set.
    std::optional<Eigen::Vector3d> cursorPosition;
    // The desktop viewport's selected element, drawn in the selection colour (muscles, joint
    // axes and markers twice as thick), and the elements it does not draw (nor pick).
    std::optional<ElementKey> selected;
    std::set<ElementKey> hidden;

    bool isSelected(ElementKind kind, const std::string &id) const
    {
        return selected && selected->kind == kind && selected->id == id;
    }
    bool isHidden(ElementKind kind, const std::string &id) const
    {
        return !hidden.empty() && hidden.count({kind, id}) > 0;
    }

    // GaitSym 2014's look: flat shading, its four lights and material, its colours (green
    // bodies, opaque magenta wrap cylinders), no shadows, no sky, no fading.
    static RenderStyle gaitsym2014();
};

// GaitSym 2014's activation colour map: r = 1 − a, g = 2a (a < 0.5) or 2(1 − a), b = a.
Colour activationColour(double activation, float alpha);

} // namespace gaitsym::render
