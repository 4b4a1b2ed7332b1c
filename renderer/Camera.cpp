// SPDX-License-Identifier: GPL-3.0-or-later
// Camera: view and projection matrices.
#include "Camera.h"

#include <cmath>
#include <numbers>

namespace gaitsym::render {

namespace {

double radians(double degrees)
{
    return degrees * std::numbers::pi / 180.0;
}

// Z-up coordinates to the world's: with Y up, Z-up's (x, y, z) is (x, z, −y).
Eigen::Vector3d fromZUp(const Eigen::Vector3d &v, bool yUp)
{
    return yUp ? Eigen::Vector3d(v.x(), v.z(), -v.y()) : v;
}

} // namespace

Eigen::Vector3d Camera::eye() const
{
    return target + distance * fromZUp(viewDirection(*this), yUp);
}

Eigen::Vector3d Camera::up() const
{
    // cos(el) Z + sin(el) h, where h is the horizontal direction of view: perpendicular to the
    // direction of view at every elevation, and well defined looking straight down.
    const double az = radians(azimuthDegrees), el = radians(elevationDegrees);
    const Eigen::Vector3d h(-std::sin(az), std::cos(az), 0);
    return fromZUp(std::cos(el) * Eigen::Vector3d::UnitZ() + std::sin(el) * h, yUp).normalized();
}

Eigen::Matrix4d Camera::view() const
{
    const Eigen::Vector3d e = eye();
    const Eigen::Vector3d f = (target - e).normalized();
    const Eigen::Vector3d s = f.cross(up()).normalized();
    const Eigen::Vector3d u = s.cross(f);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = s.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -s.dot(e);
    m(1, 3) = -u.dot(e);
    m(2, 3) = f.dot(e);
    return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const
{
    const double f = 1.0 / std::tan(radians(fieldOfViewDegrees) / 2);
    const double n = nearClip, far = farClip;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 0) = f / aspect;
    m(1, 1) = f;
    m(2, 2) = (far + n) / (n - far);
    m(2, 3) = 2 * far * n / (n - far);
    m(3, 2) = -1;
    return m;
}

Eigen::Vector2d Camera::project(const Eigen::Vector3d &world, int width, int height) const
{
    const Eigen::Vector4d clip = projection(double(width) / height) * view() * world.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return {(ndc.x() + 1) / 2 * width, (1 - ndc.y()) / 2 * height};
}

Camera Camera::tracked(const scene::Scene &scene) const
{
    Camera c = *this;
    if (!scene.trackBodyPosition)
        return c;
    if (tracking == Tracking::FollowX)
        c.target.x() = scene.trackBodyPosition->x() + trackingOffset;
    else if (tracking == Tracking::Follow)
        c.target = *scene.trackBodyPosition;
    return c;
}

void setFrontView(Camera &camera)
{
    camera.azimuthDegrees = 90;
    camera.elevationDegrees = 0;
}

void setRightView(Camera &camera)
{
    camera.azimuthDegrees = 0;
    camera.elevationDegrees = 0;
}

void setTopView(Camera &camera)
{
    camera.azimuthDegrees = 0;
    camera.elevationDegrees = 90;
}

const std::vector<Eigen::Vector3d> &viewPresetDirections()
{
    static const std::vector<Eigen::Vector3d> presets = [] {
        std::vector<Eigen::Vector3d> v;
        for (int ring = -3; ring <= 3; ++ring) {
            const double latitude = radians(22.5 * ring);
            for (int k = 0; k < 16; ++k) {
                const double longitude = radians(22.5 * k);
                v.emplace_back(std::cos(latitude) * std::cos(longitude),
                               std::cos(latitude) * std::sin(longitude), std::sin(latitude));
            }
        }
        v.emplace_back(0, 0, 1);
        v.emplace_back(0, 0, -1);
        return v;
    }();
    return presets;
}

Eigen::Vector3d nearestViewPreset(const Eigen::Vector3d &direction)
{
    const Eigen::Vector3d d = direction.normalized();
    const auto &presets = viewPresetDirections();
    const Eigen::Vector3d *best = &presets.front();
    for (const auto &p : presets)
        if (p.dot(d) > best->dot(d))
            best = &p;
    return *best;
}

Eigen::Vector3d viewDirection(const Camera &camera)
{
    const double az = radians(camera.azimuthDegrees), el = radians(camera.elevationDegrees);
    return {std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
}

void setViewFrom(Camera &camera, const Eigen::Vector3d &direction)
{
    // The inverse of eye(): offset = (sin az cos el, −cos az cos el, sin el).
    const Eigen::Vector3d d = direction.normalized();
    const double horizontal = std::hypot(d.x(), d.y());
    camera.elevationDegrees = std::atan2(d.z(), horizontal) * 180 / std::numbers::pi;
    camera.azimuthDegrees =
        horizontal < 1e-12 ? 0 : std::atan2(d.x(), -d.y()) * 180 / std::numbers::pi;
}

} // namespace gaitsym::render
