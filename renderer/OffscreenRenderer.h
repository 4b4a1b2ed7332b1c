// SPDX-License-Identifier: GPL-3.0-or-later
// OffscreenRenderer: draws Scenes without a display or GPU, through OSMesa (Mesa's software
// rasteriser) with an OpenGL core-profile context, using the same Renderer and shaders as the
// desktop viewport. Frames are multisampled into a framebuffer object and read back.
#pragma once

#include "Renderer.h"

#include <QImage>

#include <memory>
#include <string>

namespace gaitsym::render {

class OffscreenRenderer {
public:
    // Creates the context and the renderer; on failure returns null and says why.
    static std::unique_ptr<OffscreenRenderer> create(std::string &error);
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer &) = delete;
    OffscreenRenderer &operator=(const OffscreenRenderer &) = delete;

    // One frame of width × height pixels (RGB, top row first). A null image and a message
    // when the size cannot be drawn.
    QImage render(const scene::Scene &scene, const Camera &camera, const RenderStyle &style,
                  int width, int height, std::string *error = nullptr);
    Renderer &renderer() { return m_renderer; }

private:
    OffscreenRenderer() = default;
    bool makeCurrent();
    bool resize(int width, int height, int samples, std::string &error);
    void freeFramebuffers();

    void *m_context = nullptr; // OSMesaContext
    std::vector<unsigned char> m_defaultBuffer;
    Renderer m_renderer;
    int m_width = 0, m_height = 0, m_samples = -1;
    GLuint m_msFramebuffer = 0, m_msColour = 0, m_msDepth = 0;
    GLuint m_framebuffer = 0, m_colour = 0, m_depth = 0;
};

// Writes an image as PNG to a temporary file beside `path`, then renames it into place.
bool writePng(const QImage &image, const std::string &path, std::string &error);

} // namespace gaitsym::render
