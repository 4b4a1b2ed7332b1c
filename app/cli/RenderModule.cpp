// RenderModule: the run-time module libgaitsym-render.so: the command line's FrameRenderer on
// the offscreen renderer (OSMesa), the camera and the movie writer.
#include "FrameRenderer.h"

#include "Camera.h"
#include "MovieWriter.h"
#include "OffscreenRenderer.h"
#include "RenderStyle.h"

#include <QImage>

#include <cmath>
#include <memory>

namespace gaitsym {

namespace {

// The box around the bodies (their meshes, or placeholder boxes) in a scene.
Eigen::AlignedBox3d bodyBounds(const scene::Scene &s)
{
    Eigen::AlignedBox3d box;
    for (const auto &b : s.bodies) {
        if (b.mesh) {
            const Eigen::AlignedBox3d &m = b.mesh->bounds;
            for (int corner = 0; corner < 8; ++corner)
                box.extend(b.pose.toWorld(m.corner(Eigen::AlignedBox3d::CornerType(corner))));
        } else {
            box.extend(b.pose.position - 0.5 * b.placeholderSize.norm() * Eigen::Vector3d::Ones());
            box.extend(b.pose.position + 0.5 * b.placeholderSize.norm() * Eigen::Vector3d::Ones());
        }
    }
    return box;
}

class OffscreenFrameRenderer : public FrameRenderer {
public:
    OffscreenFrameRenderer(const FrameOptions &options,
                           std::unique_ptr<render::OffscreenRenderer> renderer)
        : m_options(options), m_renderer(std::move(renderer))
    {
        m_style.wireframe = options.wireframe;
    }

    void setUpCamera(const scene::Scene &first) override
    {
        // GaitSym 2014's side view, aimed at the model and far enough to show it, following
        // the INTERFACE TrackBodyID body's X when there is one.
        const FrameOptions &options = m_options;
        render::Camera &camera = m_camera;
        camera.yUp = first.yUp;
        const Eigen::AlignedBox3d bounds = bodyBounds(first);
        camera.target = Eigen::Vector3d::Zero();
        if (options.target)
            camera.target = *options.target;
        else if (!bounds.isEmpty())
            camera.target = bounds.center();
        if (options.fieldOfView)
            camera.fieldOfViewDegrees = *options.fieldOfView;
        if (options.distance) {
            camera.distance = *options.distance;
        } else if (!bounds.isEmpty()) {
            // The model's largest extent fills about 60% of the picture's height.
            const double extent = std::max(bounds.sizes().maxCoeff(), 0.1);
            camera.distance =
                extent / 0.6 / (2 * std::tan(camera.fieldOfViewDegrees * M_PI / 360.0));
        }
        camera.nearClip = camera.distance / 50;
        camera.farClip = camera.distance * 20;
        if (options.azimuth)
            camera.azimuthDegrees = *options.azimuth;
        if (options.elevation)
            camera.elevationDegrees = *options.elevation;
        const std::string tracking =
            options.tracking.value_or(first.trackBodyPosition ? "x" : "none");
        camera.tracking = tracking == "full" ? render::Tracking::Follow
                          : tracking == "x"  ? render::Tracking::FollowX
                                             : render::Tracking::None;
        camera.trackingOffset = options.trackingOffset;
        if (camera.tracking == render::Tracking::FollowX && !options.target &&
            first.trackBodyPosition)
            camera.trackingOffset += camera.target.x() - first.trackBodyPosition->x();
    }

    bool draw(const scene::Scene &scene, std::string &error) override
    {
        m_image = m_renderer->render(scene, m_camera.tracked(scene), m_style, m_options.width,
                                     m_options.height, &error);
        return !m_image.isNull();
    }

    bool writePng(const std::string &path, std::string &error) override
    {
        return render::writePng(m_image, path, error);
    }

    bool startMovie(const std::string &file, double fps, std::string &error) override
    {
        if (render::MovieWriter::findFfmpeg().empty()) {
            error = render::MovieWriter::ffmpegMissingMessage();
            return false;
        }
        return m_movie.start(file, m_options.width, m_options.height, fps, error);
    }
    bool addMovieFrame(std::string &error) override { return m_movie.addFrame(m_image, error); }
    bool movieActive() const override { return m_movie.active(); }
    bool finishMovie(std::string &error) override { return m_movie.finish(error); }

private:
    FrameOptions m_options;
    std::unique_ptr<render::OffscreenRenderer> m_renderer;
    render::Camera m_camera;
    render::RenderStyle m_style;
    render::MovieWriter m_movie;
    QImage m_image;
};

} // namespace

} // namespace gaitsym

extern "C" __attribute__((visibility("default"))) gaitsym::FrameRenderer *
gaitsym_create_frame_renderer(const gaitsym::FrameOptions &options, std::string &error)
{
    auto renderer = gaitsym::render::OffscreenRenderer::create(error);
    if (!renderer)
        return nullptr;
    return new gaitsym::OffscreenFrameRenderer(options, std::move(renderer));
}
