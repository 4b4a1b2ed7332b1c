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
    const double az = radians(azimuthDegrees), el = radians(elevationDegrees);
    const Eigen::Vector3d offset(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el),
                                 std::sin(el));
    return target + distance * fromZUp(offset, yUp);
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

} // namespace gaitsym::render
