// SPDX-License-Identifier: GPL-3.0-or-later
// RenderModule: the run-time module libgaitsym-render.so: the command line's FrameRenderer on
// the offscreen renderer (OSMesa), the camera and the movie writer.
#include "FrameRenderer.h"

#include "Bounds.h"
#include "Camera.h"
#include "MovieWriter.h"
#include "OffscreenRenderer.h"
#include "RenderStyle.h"

#include <QImage>

#include <cmath>
#include <memory>

namespace gaitsym {

namespace {

class OffscreenFrameRenderer : public FrameRenderer {
public:
    OffscreenFrameRenderer(const FrameOptions &options,
                           std::unique_ptr<render::OffscreenRenderer> renderer)
        : m_options(options), m_renderer(std::move(renderer))
    {
        m_style.wireframe = options.wireframe;
        m_style.shadows = options.shadows;
        if (options.bodyColour)
            m_style.body = render::Colour::rgb((*options.bodyColour)[0], (*options.bodyColour)[1],
                                               (*options.bodyColour)[2]);
    }

    void setUpCamera(const scene::Scene &first) override
    {
        // GaitSym 2014's side view, aimed at the model and far enough to show it, following
        // the INTERFACE TrackBodyID body's X when there is one.
        const FrameOptions &options = m_options;
        render::Camera &camera = m_camera;
        camera.yUp = first.yUp;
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
        // Aimed at what is drawn (meshes included) from that direction, the model spanning
        // most of the picture, as the window's Frame the Model does.
        const Eigen::AlignedBox3d bounds = render::sceneBounds(first, m_style);
        const double aspect = double(options.width) / options.height;
        if (options.fieldOfView)
            camera.fieldOfViewDegrees = *options.fieldOfView;
        render::frameBox(camera, bounds, aspect);
        if (options.target)
            camera.target = *options.target;
        if (options.distance)
            camera.distance = *options.distance;
        else if (options.target)
            camera.distance = render::framingDistance(camera, bounds, aspect);
        camera.nearClip = std::min(camera.nearClip, camera.distance / 50);
        camera.farClip = std::max(camera.farClip, camera.distance * 20);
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
