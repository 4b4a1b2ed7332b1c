// SPDX-License-Identifier: GPL-3.0-or-later
// FrameOutput: frames, snapshots and movies of a command-line run.
#include "FrameOutput.h"

#include "io/RuntimeModule.h"
#include "sim/Simulation.h"

#include <QDir>
#include <QTemporaryFile>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace gaitsym {

namespace {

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
                                                const std::string &graphicsRoot, std::string &error)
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
        const std::string folder = std::filesystem::path(options.movieFile).parent_path().string();
        if (!folderIsWritable(folder.empty() ? "." : folder, error))
            return nullptr;
    }

    SceneBuilderOptions sceneOptions;
    sceneOptions.graphicsRoot = graphicsRoot;
    std::unique_ptr<FrameOutput> out(new FrameOutput(simulation, options, sceneOptions));
    std::string moduleError;
    auto create = reinterpret_cast<CreateFrameRenderer>(
        loadModuleSymbol(kRenderModule, kCreateFrameRendererSymbol, moduleError));
    if (!create) {
        error = "drawing (--frames, --snapshot, --movie) is not available: " + moduleError;
        return nullptr;
    }
    out->m_renderer.reset(create(options, error));
    if (!out->m_renderer)
        return nullptr;
    out->m_renderer->setUpCamera(out->m_builder.build());

    const double limit = simulation.timeLimit();
    if (!options.framesFolder.empty() && limit > 0)
        out->m_framesExpected = (long long)(std::floor(limit * options.fps + 1e-9)) + 1;
    out->m_clock.fps = options.fps;
    out->m_snapshotDone.assign(options.snapshots.size(), false);

    if (!options.movieFile.empty() &&
        !out->m_renderer->startMovie(options.movieFile, options.fps, error)) {
        error = "--movie: " + error;
        return nullptr;
    }
    return out;
}

bool FrameOutput::draw(std::string &error)
{
    return m_renderer->draw(m_builder.build(), error);
}

bool FrameOutput::update(std::string &error)
{
    const double t = m_simulation.time(), h = m_simulation.stepSize();
    const bool streaming = !m_options.framesFolder.empty() || m_renderer->movieActive();
    // The picture of this state, drawn at most once.
    bool drawn = false;
    auto current = [&]() {
        if (!drawn)
            drawn = draw(error);
        return drawn;
    };
    while (streaming && m_clock.due(t, h)) {
        if (!current())
            return false;
        if (!m_options.framesFolder.empty()) {
            const std::string path = m_options.framesFolder + "/" + frameFileName(m_clock.next);
            std::string message;
            if (!m_renderer->writePng(path, message)) {
                error = "cannot write the frame " + path + ": " + message;
                return false;
            }
        }
        if (m_renderer->movieActive() && !m_renderer->addMovieFrame(error))
            return false;
        ++m_clock.next;
        ++m_framesWritten;
    }
    for (size_t i = 0; i < m_options.snapshots.size(); ++i) {
        const auto &[time, file] = m_options.snapshots[i];
        if (m_snapshotDone[i] || t < time - 0.5 * h)
            continue;
        if (!current())
            return false;
        std::string message;
        if (!m_renderer->writePng(file, message)) {
            error = "cannot write the snapshot " + file + ": " + message;
            return false;
        }
        m_snapshotDone[i] = true;
    }
    return true;
}

bool FrameOutput::finish(std::string &error)
{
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
        if (!draw(message) || !m_renderer->writePng(file, message)) {
            error = "cannot write the snapshot " + file + ": " + message;
            ok = false;
        }
        m_snapshotDone[i] = true;
    }
    if (m_renderer->movieActive() && !m_renderer->finishMovie(error))
        return false;
    return ok;
}

} // namespace gaitsym
