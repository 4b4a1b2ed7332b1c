// FrameOutput: pictures of a command-line run: numbered PNG frames at fixed simulation-time
// intervals (--frames), single snapshots (--snapshot), and a movie streamed to ffmpeg
// (--movie), all drawn offscreen through OSMesa with the renderer the desktop uses.
#pragma once

#include "Camera.h"
#include "FrameClock.h"
#include "FrameOptions.h"
#include "MovieWriter.h"
#include "OffscreenRenderer.h"
#include "RenderStyle.h"
#include "scene/SceneBuilder.h"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

class Simulation;

class FrameOutput {
public:
    // Checks the folders and files and starts the renderer (and ffmpeg) before the run;
    // returns null with the reason when it cannot.
    static std::unique_ptr<FrameOutput> start(Simulation &simulation, const FrameOptions &options,
                                              const std::string &graphicsRoot, bool progress,
                                              std::string &error);
    ~FrameOutput();

    // Mesh warnings (located) found while loading the bodies' graphics.
    const DiagnosticList &diagnostics() const { return m_builder.diagnostics(); }
    // Called before the first step and after every step: writes what is due now.
    bool update(std::string &error);
    // After the run: snapshots whose time was never reached are taken now; the movie is
    // finished. Returns false and a message on failure.
    bool finish(std::string &error);

    int framesWritten() const { return m_framesWritten; }
    // Frames the whole run will write (for the progress line).
    long long framesExpected() const { return m_framesExpected; }
    const render::Camera &camera() const { return m_camera; }

private:
    FrameOutput(Simulation &simulation, const FrameOptions &options,
                const SceneBuilderOptions &sceneOptions);
    QImage draw(std::string &error);

    Simulation &m_simulation;
    FrameOptions m_options;
    SceneBuilder m_builder;
    std::unique_ptr<render::OffscreenRenderer> m_renderer;
    render::Camera m_camera;
    render::RenderStyle m_style;
    render::FrameClock m_clock;
    long long m_framesExpected = 0;
    int m_framesWritten = 0;
    std::vector<bool> m_snapshotDone;
    render::MovieWriter m_movie;
    bool m_progress = false;
};

// The frame file name for frame n: frame000000.png (six digits, more when needed).
std::string frameFileName(long long n);

} // namespace gaitsym
