// SPDX-License-Identifier: GPL-3.0-or-later
// FrameOutput: pictures of a command-line run: numbered PNG frames at fixed simulation-time
// intervals (--frames), single snapshots (--snapshot), and a movie streamed to ffmpeg
// (--movie), all drawn offscreen through OSMesa with the renderer the desktop uses, which is
// loaded from its run-time module when a run first asks for pictures.
#pragma once

#include "FrameClock.h"
#include "FrameOptions.h"
#include "FrameRenderer.h"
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
                                              const std::string &graphicsRoot, std::string &error);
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

private:
    FrameOutput(Simulation &simulation, const FrameOptions &options,
                const SceneBuilderOptions &sceneOptions);
    bool draw(std::string &error);

    Simulation &m_simulation;
    FrameOptions m_options;
    SceneBuilder m_builder;
    std::unique_ptr<FrameRenderer> m_renderer;
    render::FrameClock m_clock;
    long long m_framesExpected = 0;
    int m_framesWritten = 0;
    std::vector<bool> m_snapshotDone;
};

// The frame file name for frame n: frame000000.png (six digits, more when needed).
std::string frameFileName(long long n);

} // namespace gaitsym
