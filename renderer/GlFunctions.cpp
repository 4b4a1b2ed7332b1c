// SPDX-License-Identifier: GPL-3.0-or-later
// GlFunctions: resolving the entry points.
#include "GlFunctions.h"

namespace gaitsym::render {

bool GlFunctions::load(ProcResolver resolve, void *context, std::string &error)
{
#define GAITSYM_GL_LOAD(name)                                                                      \
    name = reinterpret_cast<decltype(name)>(resolve("gl" #name, context));                         \
    if (!name) {                                                                                   \
        error = "the OpenGL context has no gl" #name " (OpenGL 3.3 core is needed)";               \
        return false;                                                                              \
    }
    GAITSYM_GL_FUNCTIONS(GAITSYM_GL_LOAD)
#undef GAITSYM_GL_LOAD
    return true;
}

} // namespace gaitsym::render
