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

# The program's data (the example models and their meshes): ${CMAKE_INSTALL_DATADIR}/gaitsym,
# found the same way relative to the executable. The build tree's programs (app/cli, app/gui)
# find the source's resources/examples through a link at that relative place.
set(GAITSYM_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/gaitsym")
file(RELATIVE_PATH GAITSYM_DATA_DIR "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/gaitsym")
get_filename_component(GAITSYM_BUILD_DATA_DIR "${CMAKE_BINARY_DIR}/app/cli/${GAITSYM_DATA_DIR}"
                       ABSOLUTE)
file(MAKE_DIRECTORY "${GAITSYM_BUILD_DATA_DIR}")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/resources/examples" "${GAITSYM_BUILD_DATA_DIR}/examples"
     SYMBOLIC)

# The desktop's name for the application (the .desktop file, the AppStream component, the icon),
# and the icon's sizes: PNGs in packaging/icons/hicolor/<size>x<size>/apps/, made from the SVG
# beside them by tools/make-icons.sh.
set(GAITSYM_DESKTOP_ID "org.gaitsym.GaitSym")
set(GAITSYM_ICON_SIZES 16 22 24 32 48 64 128 256 512)
set(GAITSYM_WINDOW_ICON_FILES)
foreach(size IN ITEMS 16 24 32 48 64 128 256)
    list(APPEND GAITSYM_WINDOW_ICON_FILES
         "${PROJECT_SOURCE_DIR}/packaging/icons/hicolor/${size}x${size}/apps/${GAITSYM_DESKTOP_ID}.png")
endforeach()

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
endif()

# Installing and packaging: licence, examples, documentation, desktop integration, man pages and
# the .deb (packaging/).
add_subdirectory(packaging)

if(GAITSYM_BUILD_TESTS)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
    find_package(Python3 COMPONENTS Interpreter)
    add_subdirectory(tests)
endif()
