// SPDX-License-Identifier: GPL-3.0-or-later
// The OSMesa calls, kept apart from the renderer's GL headers (osmesa.h brings in the
// compatibility-profile gl.h).
#include <GL/osmesa.h>

namespace gaitsym::render::osmesa {

void *createCoreContext()
{
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    return OSMesaCreateContextAttribs(attributes, nullptr);
}

bool makeCurrent(void *context, void *buffer, int width, int height)
{
    return OSMesaMakeCurrent(static_cast<OSMesaContext>(context), buffer, GL_UNSIGNED_BYTE, width,
                             height);
}

void destroy(void *context)
{
    OSMesaDestroyContext(static_cast<OSMesaContext>(context));
}

void *procAddress(const char *name, void * /*context*/)
{
    return reinterpret_cast<void *>(OSMesaGetProcAddress(name));
}

} // namespace gaitsym::render::osmesa
