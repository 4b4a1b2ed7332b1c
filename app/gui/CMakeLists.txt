# SPDX-License-Identifier: GPL-3.0-or-later
# gaitsym-gui: the Qt Widgets desktop application around simcore and renderer.
add_library(gaitsym_gui_lib STATIC
    construction/Markers.cpp
    construction/MeshImport.cpp
    construction/Mirror.cpp
    construction/Posing.cpp
    EditorPanel.cpp
    editing/ElementDialog.cpp
    editing/ElementTree.cpp
    editing/ModelEditing.cpp
    editing/ModelTextEdits.cpp
    MainWindow.cpp
    ModelDocument.cpp
    ModelEditor.cpp
    OptimisationDock.cpp
    Preferences.cpp
    PlotDock.cpp
    SimulationWorker.cpp
    Viewport.cpp
    ViewControl.cpp
    XmlHighlighter.cpp
)
set_target_properties(gaitsym_gui_lib PROPERTIES AUTOMOC ON)
target_include_directories(gaitsym_gui_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitsym_gui_lib PUBLIC simcore assimp::assimp renderer Qt6::Widgets Qt6::OpenGLWidgets
    Qt6::Charts)
target_compile_definitions(gaitsym_gui_lib PRIVATE GAITSYM_ODE_VERSION="${ODE_VERSION}")

add_executable(gaitsym-gui main.cpp)
# simcore_meshes is linked into each executable (object files), so its reader is installed.
target_link_libraries(gaitsym-gui PRIVATE gaitsym_gui_lib simcore_meshes)
target_compile_definitions(gaitsym-gui PRIVATE
    GAITSYM_VERSION="${PROJECT_VERSION}"
    GAITSYM_DESKTOP_ID="${GAITSYM_DESKTOP_ID}")
# The window's icon, from packaging/icons (the same pictures the desktop's menu shows).
qt_add_resources(gaitsym-gui gaitsym_icons PREFIX /icons BASE ${PROJECT_SOURCE_DIR}/packaging/icons
    FILES ${GAITSYM_WINDOW_ICON_FILES})
install(TARGETS gaitsym-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
