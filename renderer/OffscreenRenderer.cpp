// SPDX-License-Identifier: GPL-3.0-or-later
// OffscreenRenderer: OSMesa context, framebuffers and read-back.
#include "OffscreenRenderer.h"

#include <QSaveFile>

namespace gaitsym::render {

namespace osmesa {
void *createCoreContext();
bool makeCurrent(void *context, void *buffer, int width, int height);
void destroy(void *context);
void *procAddress(const char *name, void *context);
} // namespace osmesa

namespace {
constexpr int kDefaultBufferSize = 16; // the context's own buffer; frames go to an FBO
} // namespace

std::unique_ptr<OffscreenRenderer> OffscreenRenderer::create(std::string &error)
{
    std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer());
    r->m_context = osmesa::createCoreContext();
    if (!r->m_context) {
        error = "OSMesa could not create an OpenGL 3.3 core-profile context (is libosmesa6 "
                "installed?)";
        return nullptr;
    }
    r->m_defaultBuffer.resize(kDefaultBufferSize * kDefaultBufferSize * 4);
    if (!r->makeCurrent()) {
        error = "OSMesa could not make its context current";
        return nullptr;
    }
    if (!r->m_renderer.initialise(osmesa::procAddress, r->m_context, error))
        return nullptr;
    return r;
}

OffscreenRenderer::~OffscreenRenderer()
{
    if (!m_context)
        return;
    if (makeCurrent()) {
        freeFramebuffers();
        m_renderer.release();
    }
    osmesa::destroy(m_context);
}

bool OffscreenRenderer::makeCurrent()
{
    return osmesa::makeCurrent(m_context, m_defaultBuffer.data(), kDefaultBufferSize,
                               kDefaultBufferSize);
}

void OffscreenRenderer::freeFramebuffers()
{
    const GlFunctions &gl = m_renderer.gl();
    if (!gl.DeleteFramebuffers)
        return;
    for (GLuint *fb : {&m_msFramebuffer, &m_framebuffer})
        if (*fb)
            gl.DeleteFramebuffers(1, fb);
    for (GLuint *rb : {&m_msColour, &m_msDepth, &m_colour, &m_depth})
        if (*rb)
            gl.DeleteRenderbuffers(1, rb);
    m_msFramebuffer = m_framebuffer = m_msColour = m_msDepth = m_colour = m_depth = 0;
    m_width = m_height = 0;
}

bool OffscreenRenderer::resize(int width, int height, int samples, std::string &error)
{
    if (width == m_width && height == m_height && samples == m_samples)
        return true;
    freeFramebuffers();
    const GlFunctions &gl = m_renderer.gl();
    GLint maxSize = 0, maxSamples = 0;
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    gl.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (width > maxSize || height > maxSize) {
        error = "the frame size " + std::to_string(width) + "x" + std::to_string(height) +
                " is larger than this OpenGL allows (" + std::to_string(maxSize) + " pixels)";
        return false;
    }
    samples = std::min(samples, int(maxSamples));
    auto makeTarget = [&](GLuint &fb, GLuint &colour, GLuint &depth, int n) {
        gl.GenFramebuffers(1, &fb);
        gl.BindFramebuffer(GL_FRAMEBUFFER, fb);
        gl.GenRenderbuffers(1, &colour);
        gl.BindRenderbuffer(GL_RENDERBUFFER, colour);
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_RGBA8, width, height);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
        gl.GenRenderbuffers(1, &depth);
        gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_DEPTH_COMPONENT24, width, height);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        return gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    };
    bool ok = makeTarget(m_framebuffer, m_colour, m_depth, 0);
    if (ok && samples > 1)
        ok = makeTarget(m_msFramebuffer, m_msColour, m_msDepth, samples);
    if (!ok) {
        error = "OpenGL could not make a " + std::to_string(width) + "x" + std::to_string(height) +
                " framebuffer";
        freeFramebuffers();
        return false;
    }
    m_width = width;
    m_height = height;
    m_samples = samples;
    return true;
}

QImage OffscreenRenderer::render(const scene::Scene &scene, const Camera &camera,
                                 const RenderStyle &style, int width, int height,
                                 std::string *error)
{
    std::string message;
    if (width <= 0 || height <= 0) {
        message = "the frame size must be positive";
    } else if (!makeCurrent()) {
        message = "OSMesa could not make its context current";
    } else if (resize(width, height, style.samples, message)) {
        const GlFunctions &gl = m_renderer.gl();
        gl.BindFramebuffer(GL_FRAMEBUFFER, m_msFramebuffer ? m_msFramebuffer : m_framebuffer);
        m_renderer.draw(scene, camera, style, width, height);
        if (m_msFramebuffer) {
            gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_msFramebuffer);
            gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, m_framebuffer);
            gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                               GL_NEAREST);
        }
        gl.BindFramebuffer(GL_FRAMEBUFFER, m_framebuffer);
        QImage image(width, height, QImage::Format_RGBA8888);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
        gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        // OpenGL's rows run from the bottom; the image's from the top.
        return image.mirrored(false, true).convertToFormat(QImage::Format_RGB888);
    }
    if (error)
        *error = message;
    return {};
}

bool writePng(const QImage &image, const std::string &path, std::string &error)
{
    QSaveFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::WriteOnly)) {
        error = file.errorString().toStdString();
        return false;
    }
    if (!image.save(&file, "PNG")) {
        error = "the PNG could not be encoded";
        file.cancelWriting();
        return false;
    }
    if (!file.commit()) {
        error = file.errorString().toStdString();
        return false;
    }
    return true;
}

} // namespace gaitsym::render
