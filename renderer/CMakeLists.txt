# SPDX-License-Identifier: GPL-3.0-or-later
# renderer: draws a Scene with OpenGL 3.3 core; headless through OSMesa. Depends on
# simcore/scene (header-only data), Eigen, Qt6::Gui (images) and OSMesa, nothing else.
set(GAITSYM_SHADER_DIR ${PROJECT_SOURCE_DIR}/resources/shaders)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${GAITSYM_SHADER_DIR}/scene.vert ${GAITSYM_SHADER_DIR}/scene.frag)
file(READ ${GAITSYM_SHADER_DIR}/scene.vert GAITSYM_SCENE_VERT)
file(READ ${GAITSYM_SHADER_DIR}/scene.frag GAITSYM_SCENE_FRAG)
configure_file(Shaders.h.in ${CMAKE_CURRENT_BINARY_DIR}/Shaders.h @ONLY)

add_library(renderer STATIC
    Bounds.cpp
    Camera.cpp
    GlFunctions.cpp
    MovieWriter.cpp
    OffscreenContext.cpp
    OffscreenRenderer.cpp
    Picking.cpp
    Normals.cpp
    Renderer.cpp
    Simplify.cpp
)
target_include_directories(renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/simcore PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(renderer PUBLIC Qt6::Gui Eigen3::Eigen PRIVATE PkgConfig::OSMESA)
# Linked into the command line's run-time module libgaitsym-render.so as well as the desktop.
set_target_properties(renderer PROPERTIES POSITION_INDEPENDENT_CODE ON)
