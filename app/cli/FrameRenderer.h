// SPDX-License-Identifier: GPL-3.0-or-later
// FrameRenderer: what the command line's pictures need from the renderer, behind a plain
// interface. It lives in the run-time module libgaitsym-render.so (RenderModule.cpp), which
// brings OpenGL through OSMesa, LLVM and Qt Gui with it, so a run that draws nothing loads none
// of them. The command line and the module share this header and scene::Scene, plain data.
#pragma once

#include "FrameOptions.h"
#include "scene/Scene.h"

#include <string>

namespace gaitsym {

class FrameRenderer {
public:
    virtual ~FrameRenderer() = default;
    // Places the camera for the run from its first scene and the command line's camera options.
    virtual void setUpCamera(const scene::Scene &first) = 0;
    // Draws the scene (the camera following its tracked body); the picture is kept for the
    // calls below. False, with the reason, when it cannot be drawn.
    virtual bool draw(const scene::Scene &scene, std::string &error) = 0;
    virtual bool writePng(const std::string &path, std::string &error) = 0;
    // The movie (ffmpeg): started before the run, fed with the drawn picture, finished after.
    virtual bool startMovie(const std::string &file, double fps, std::string &error) = 0;
    virtual bool addMovieFrame(std::string &error) = 0;
    virtual bool movieActive() const = 0;
    virtual bool finishMovie(std::string &error) = 0;
};

// The module's entry point: an offscreen renderer for pictures of the options' size, or null
// with the reason.
using CreateFrameRenderer = FrameRenderer *(*)(const FrameOptions &options, std::string &error);
inline constexpr const char *kRenderModule = "libgaitsym-render.so";
inline constexpr const char *kCreateFrameRendererSymbol = "gaitsym_create_frame_renderer";

} // namespace gaitsym
