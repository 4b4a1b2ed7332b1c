# SPDX-License-Identifier: GPL-3.0-or-later
# gaitsym: the command-line program. It links what a simulation needs (simcore: Qt Core, ODE);
# drawing comes from the run-time module libgaitsym-render.so (the renderer, OSMesa, Qt Gui) and
# mesh reading from libgaitsym-mesh.so (simcore/), loaded when a run first needs them.
add_library(gaitsym_cli_options STATIC CommandLine.cpp)
target_link_libraries(gaitsym_cli_options PUBLIC simcore)
target_include_directories(gaitsym_cli_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(gaitsym main.cpp BatchCommand.cpp OptimiseCommand.cpp OptimiseFolder.cpp
    FrameOutput.cpp)
target_link_libraries(gaitsym PRIVATE gaitsym_cli_options simcore_batch simcore)
# FrameClock.h only (header-only); the renderer itself is in the module.
target_include_directories(gaitsym PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
target_compile_definitions(gaitsym PRIVATE
    GAITSYM_VERSION="${PROJECT_VERSION}"
    GAITSYM_ODE_VERSION="${ODE_VERSION}")
install(TARGETS gaitsym RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_library(gaitsym-render MODULE RenderModule.cpp)
target_include_directories(gaitsym-render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitsym-render PRIVATE renderer)
set_target_properties(gaitsym-render PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GAITSYM_BUILD_MODULE_DIR}
    CXX_VISIBILITY_PRESET hidden)
install(TARGETS gaitsym-render LIBRARY DESTINATION ${GAITSYM_INSTALL_MODULE_DIR})
# Building gaitsym builds what it may load.
add_dependencies(gaitsym gaitsym-mesh gaitsym-render)
if(TARGET gaitsym-mpi)
    add_dependencies(gaitsym gaitsym-mpi)
endif()
if(TARGET gaitsym-optimise)
    add_dependencies(gaitsym gaitsym-optimise)
endif()
