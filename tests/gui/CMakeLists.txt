# SPDX-License-Identifier: GPL-3.0-or-later
# GUI tests: the real widgets under Xvfb (QOpenGLWidget needs a real OpenGL context, which the
# offscreen platform cannot give). Normal build only.
if(TARGET gaitsym_gui_lib)
    find_program(XVFB_RUN xvfb-run REQUIRED)
    add_executable(tst_gui tst_gui.cpp tst_window.cpp tst_editing.cpp tst_elementtree.cpp
        tst_modelbuilding.cpp tst_construction.cpp tst_mirror.cpp tst_markers.cpp
        tst_posing.cpp tst_workedexample.cpp tst_optimisation.cpp GuiTestSupport.h)
    set_target_properties(tst_gui PROPERTIES AUTOMOC ON)
    target_link_libraries(tst_gui PRIVATE gaitsym_gui_lib simcore_meshes Qt6::Test)
    target_include_directories(tst_gui PRIVATE ${PROJECT_SOURCE_DIR}/tests/renderer
        ${PROJECT_SOURCE_DIR}/tests/common)
    target_compile_definitions(tst_gui PRIVATE
        GAITSYM_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
        GAITSYM_SHARED_DIR="${GAITSYM_SHARED_DIR}"
        GAITSYM_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests"
        GAITSYM_GUI_EXECUTABLE="$<TARGET_FILE:gaitsym-gui>"
        GAITSYM_BINARY="$<TARGET_FILE:gaitsym>"
        GAITSYM_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
    add_dependencies(tst_gui gaitsym-gui gaitsym)
    add_test(NAME gui COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:tst_gui>)
    set_tests_properties(gui PROPERTIES LABELS "gui" ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()
