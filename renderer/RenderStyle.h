// RenderStyle: what is drawn and in which colours and sizes. The defaults are GaitSym 2014's
// (behaviour notes 5.3), with a floor and translucent geoms added.
#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>

namespace gaitsym::render {

struct Colour {
    float r = 0, g = 0, b = 0, a = 1;
    static constexpr Colour rgb(int r, int g, int b, int a = 255)
    {
        return {r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f};
    }
};

struct RenderStyle {
    Colour background = Colour::rgb(255, 255, 255);
    Colour environment = Colour::rgb(0, 255, 255);
    Colour body = Colour::rgb(0, 255, 0);
    Colour joint = Colour::rgb(0, 0, 255);
    Colour geom = Colour::rgb(255, 255, 0, 128);
    Colour geomForce = Colour::rgb(255, 255, 0);
    Colour strap = Colour::rgb(255, 0, 0);
    Colour strapForce = Colour::rgb(255, 0, 0);
    Colour strapCylinder = Colour::rgb(255, 0, 255);
    Colour reporter = Colour::rgb(255, 128, 0);
    Colour dataTarget = Colour::rgb(255, 0, 128);
    Colour floor = Colour::rgb(205, 205, 200);
    Colour floorGrid = Colour::rgb(120, 120, 120);
    Colour cursor = Colour::rgb(255, 255, 255);

    double environmentAxisSize = 1;
    double bodyAxisSize = 0.1;
    double jointAxisSize = 0.05;
    double geomForceScale = 0.00001, geomForceRadius = 0.01;
    double strapRadius = 0.005, strapForceRadius = 0.01, strapForceScale = 0.00001;
    double strapCylinderLength = 0.04;
    double reporterRadius = 0.005;
    double dataTargetRadius = 0.005;
    double gridSpacing = 1; // floor grid lines, metres
    double cursorRadius = 0.005;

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
};

// GaitSym 2014's activation colour map: r = 1 − a, g = 2a (a < 0.5) or 2(1 − a), b = a.
Colour activationColour(double activation, float alpha);

} // namespace gaitsym::render
