# SPDX-License-Identifier: GPL-3.0-or-later
# GaitSym: one build for the simulation core, the command line and the tests.
cmake_minimum_required(VERSION 3.24)
project(GaitSym VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(GAITSYM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAITSYM_BUILD_TESTS "Build the Qt Test suites" ON)

add_compile_options(-Wall -Wextra)
if(GAITSYM_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp 5.2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Run-time modules (mesh reading, drawing) that a plain `gaitsym` run does not load: installed in
# ${CMAKE_INSTALL_LIBDIR}/gaitsym, and found relative to the executable. In the build tree they
# sit at the same place relative to app/cli/gaitsym, so one relative path serves both trees.
include(GNUInstallDirs)
set(GAITSYM_INSTALL_MODULE_DIR "${CMAKE_INSTALL_LIBDIR}/gaitsym")
file(RELATIVE_PATH GAITSYM_MODULE_DIR "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_LIBDIR}/gaitsym")
get_filename_component(GAITSYM_BUILD_MODULE_DIR "${CMAKE_BINARY_DIR}/app/cli/${GAITSYM_MODULE_DIR}"
                       ABSOLUTE)

add_subdirectory(simcore)
add_subdirectory(renderer)
add_subdirectory(app/cli)
# The desktop application: in the normal build (the sanitizer tree tests the core and the
# command line, as the GUI tests need a display).
if(NOT GAITSYM_SANITIZE)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Charts)
    add_subdirectory(app/gui)
endif()

if(GAITSYM_BUILD_TESTS)
    enable_testing()
    find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
    find_package(Python3 COMPONENTS Interpreter)
    add_subdirectory(tests)
endif()
