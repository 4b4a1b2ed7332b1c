// SPDX-License-Identifier: GPL-3.0-or-later
// GlFunctions: the OpenGL 3.3 core entry points the renderer uses, resolved through the
// current context's own loader (QOpenGLContext::getProcAddress on screen,
// OSMesaGetProcAddress headless) so that it never matters which libGL the linker picked.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <string>

namespace gaitsym::render {

using ProcResolver = void *(*)(const char *name, void *context);

// X(name) for each function: the member is `name` without its gl prefix.
#define GAITSYM_GL_FUNCTIONS(X)                                                                    \
    X(ActiveTexture)                                                                               \
    X(AttachShader)                                                                                \
    X(BindBuffer)                                                                                  \
    X(BindFramebuffer)                                                                             \
    X(BindRenderbuffer) X(BindVertexArray) X(BlendFunc) X(BlitFramebuffer) X(BufferData)           \
        X(BufferSubData) X(CheckFramebufferStatus) X(Clear) X(ClearColor) X(CompileShader)         \
            X(CreateProgram) X(CreateShader) X(CullFace) X(DeleteBuffers) X(DeleteFramebuffers)    \
                X(DeleteProgram) X(DeleteRenderbuffers) X(DeleteShader) X(DeleteVertexArrays)      \
                    X(DepthFunc) X(DepthMask) X(Disable) X(DrawArrays) X(DrawElements) X(Enable)   \
                        X(EnableVertexAttribArray) X(Finish) X(FramebufferRenderbuffer)            \
                            X(FrontFace) X(GenBuffers) X(GenFramebuffers) X(GenRenderbuffers)      \
                                X(GenVertexArrays) X(GetError) X(GetIntegerv) X(GetProgramInfoLog) \
                                    X(GetProgramiv) X(GetShaderInfoLog) X(GetShaderiv)             \
                                        X(GetString) X(GetUniformLocation) X(LinkProgram)          \
                                            X(PixelStorei) X(PolygonMode) X(PolygonOffset)         \
                                                X(ReadBuffer) X(ReadPixels) X(RenderbufferStorage) \
                                                    X(RenderbufferStorageMultisample)              \
                                                        X(ShaderSource) X(Uniform1f) X(Uniform1i)  \
                                                            X(Uniform2f) X(Uniform3fv)             \
                                                                X(Uniform4fv) X(UniformMatrix3fv)  \
                                                                    X(UniformMatrix4fv)            \
                                                                        X(UseProgram)              \
                                                                            X(VertexAttribPointer) \
                                                                                X(Viewport)

struct GlFunctions {
#define GAITSYM_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
    GAITSYM_GL_FUNCTIONS(GAITSYM_GL_MEMBER)
#undef GAITSYM_GL_MEMBER

    // Resolves every function; returns false and names the first missing one in `error`.
    bool load(ProcResolver resolve, void *context, std::string &error);
};

} // namespace gaitsym::render
