// FrameOutput: frames, snapshots and movies of a command-line run.
#include "FrameOutput.h"

#include "sim/Simulation.h"

#include <QDir>
#include <QTemporaryFile>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace gaitsym {

namespace {

// The box around the bodies (their meshes, or placeholder boxes) in a scene.
Eigen::AlignedBox3d sceneBounds(const scene::Scene &s)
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

bool folderIsWritable(const std::string &folder, std::string &error)
{
    if (!QDir().mkpath(QString::fromStdString(folder))) {
        error = "cannot create the folder " + folder;
        return false;
    }
    QTemporaryFile probe(QString::fromStdString(folder) + "/.gaitsym-probe-XXXXXX");
    if (!probe.open()) {
        error = "cannot write in the folder " + folder + ": " + probe.errorString().toStdString();
        return false;
    }
    return true;
}

} // namespace

std::string frameFileName(long long n)
{
    char name[64];
    std::snprintf(name, sizeof name, "frame%06lld.png", n);
    return name;
}

FrameOutput::FrameOutput(Simulation &simulation, const FrameOptions &options,
                         const SceneBuilderOptions &sceneOptions)
    : m_simulation(simulation), m_options(options), m_builder(simulation, sceneOptions)
{
}

FrameOutput::~FrameOutput() = default;

std::unique_ptr<FrameOutput> FrameOutput::start(Simulation &simulation, const FrameOptions &options,
                                                const std::string &graphicsRoot, bool progress,
                                                std::string &error)
{
    if (!(options.fps > 0)) {
        error = "--fps must be greater than zero";
        return nullptr;
    }
    if (options.width <= 0 || options.height <= 0 || options.width > 16384 ||
        options.height > 16384) {
        error = "the frame size must be between 1x1 and 16384x16384 pixels";
        return nullptr;
    }
    if (!options.framesFolder.empty() && !folderIsWritable(options.framesFolder, error))
        return nullptr;
    for (const auto &[time, file] : options.snapshots) {
        const std::string folder = std::filesystem::path(file).parent_path().string();
        if (!folderIsWritable(folder.empty() ? "." : folder, error))
            return nullptr;
    }
    if (!options.movieFile.empty()) {
        if (render::MovieWriter::findFfmpeg().empty()) {
            error = "--movie: " + render::MovieWriter::ffmpegMissingMessage();
            return nullptr;
        }
        const std::string folder = std::filesystem::path(options.movieFile).parent_path().string();
        if (!folderIsWritable(folder.empty() ? "." : folder, error))
            return nullptr;
    }

    SceneBuilderOptions sceneOptions;
    sceneOptions.graphicsRoot = graphicsRoot;
    std::unique_ptr<FrameOutput> out(new FrameOutput(simulation, options, sceneOptions));
    out->m_progress = progress;
    out->m_renderer = render::OffscreenRenderer::create(error);
    if (!out->m_renderer)
        return nullptr;

    // The camera: GaitSym 2014's side view, aimed at the model and far enough to show it,
    // following the INTERFACE TrackBodyID body's X when there is one.
    const scene::Scene first = out->m_builder.build();
    render::Camera &camera = out->m_camera;
    camera.yUp = first.yUp;
    const Eigen::AlignedBox3d bounds = sceneBounds(first);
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
        camera.distance = extent / 0.6 / (2 * std::tan(camera.fieldOfViewDegrees * M_PI / 360.0));
    }
    camera.nearClip = camera.distance / 50;
    camera.farClip = camera.distance * 20;
    if (options.azimuth)
        camera.azimuthDegrees = *options.azimuth;
    if (options.elevation)
        camera.elevationDegrees = *options.elevation;
    const std::string tracking = options.tracking.value_or(first.trackBodyPosition ? "x" : "none");
    camera.tracking = tracking == "full" ? render::Tracking::Follow
                      : tracking == "x"  ? render::Tracking::FollowX
                                         : render::Tracking::None;
    camera.trackingOffset = options.trackingOffset;
    if (camera.tracking == render::Tracking::FollowX && !options.target && first.trackBodyPosition)
        camera.trackingOffset += camera.target.x() - first.trackBodyPosition->x();
    out->m_style.wireframe = options.wireframe;

    const double limit = simulation.timeLimit();
    if (!options.framesFolder.empty() && limit > 0)
        out->m_framesExpected = (long long)(std::floor(limit * options.fps + 1e-9)) + 1;
    out->m_clock.fps = options.fps;
    out->m_snapshotDone.assign(options.snapshots.size(), false);

    if (!options.movieFile.empty() &&
        !out->m_movie.start(options.movieFile, options.width, options.height, options.fps, error))
        return nullptr;
    return out;
}

QImage FrameOutput::draw(std::string &error)
{
    const scene::Scene scene = m_builder.build();
    return m_renderer->render(scene, m_camera.tracked(scene), m_style, m_options.width,
                              m_options.height, &error);
}

bool FrameOutput::update(std::string &error)
{
    const double t = m_simulation.time(), h = m_simulation.stepSize();
    const bool streaming = !m_options.framesFolder.empty() || m_movie.active();
    std::optional<QImage> image;
    auto current = [&]() -> const QImage * {
        if (!image)
            image = draw(error);
        return image->isNull() ? nullptr : &*image;
    };
    while (streaming && m_clock.due(t, h)) {
        const QImage *frame = current();
        if (!frame)
            return false;
        if (!m_options.framesFolder.empty()) {
            const std::string path = m_options.framesFolder + "/" + frameFileName(m_clock.next);
            std::string message;
            if (!render::writePng(*frame, path, message)) {
                error = "cannot write the frame " + path + ": " + message;
                return false;
            }
        }
        if (m_movie.active() && !m_movie.addFrame(*frame, error))
            return false;
        ++m_clock.next;
        ++m_framesWritten;
        if (m_progress && m_framesExpected > 0)
            std::fprintf(stderr, "\rgaitsym: frame %d of %lld (t = %.3f s)", m_framesWritten,
                         m_framesExpected, t);
    }
    for (size_t i = 0; i < m_options.snapshots.size(); ++i) {
        const auto &[time, file] = m_options.snapshots[i];
        if (m_snapshotDone[i] || t < time - 0.5 * h)
            continue;
        const QImage *frame = current();
        if (!frame)
            return false;
        std::string message;
        if (!render::writePng(*frame, file, message)) {
            error = "cannot write the snapshot " + file + ": " + message;
            return false;
        }
        m_snapshotDone[i] = true;
    }
    return true;
}

bool FrameOutput::finish(std::string &error)
{
    if (m_progress && m_framesWritten > 0)
        std::fprintf(stderr, "\n");
    bool ok = true;
    for (size_t i = 0; i < m_options.snapshots.size(); ++i) {
        if (m_snapshotDone[i])
            continue;
        const auto &[time, file] = m_options.snapshots[i];
        std::fprintf(stderr,
                     "gaitsym: warning: the run ended at t = %.6g s, before the snapshot time "
                     "%.6g s; %s shows the end of the run\n",
                     m_simulation.time(), time, file.c_str());
        std::string message;
        const QImage frame = draw(message);
        if (frame.isNull() || !render::writePng(frame, file, message)) {
            error = "cannot write the snapshot " + file + ": " + message;
            ok = false;
        }
        m_snapshotDone[i] = true;
    }
    if (m_movie.active() && !m_movie.finish(error))
        return false;
    return ok;
}

} // namespace gaitsym
