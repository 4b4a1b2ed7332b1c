# SPDX-License-Identifier: GPL-3.0-or-later
# renderer tests: drawn through OSMesa (no display), checked against hand-worked projections
# and against committed golden images. Set GAITSYM_UPDATE_GOLDEN=1 to rewrite the golden images
# on purpose (then look at them before committing).
add_executable(tst_renderer tst_renderer.cpp)
set_target_properties(tst_renderer PROPERTIES AUTOMOC ON)
target_include_directories(tst_renderer PRIVATE ${PROJECT_SOURCE_DIR}/tests/simcore)
target_link_libraries(tst_renderer PRIVATE simcore_meshes renderer Qt6::Test)
target_compile_definitions(tst_renderer PRIVATE
    GAITSYM_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
add_test(NAME renderer COMMAND tst_renderer)
set_tests_properties(renderer PROPERTIES LABELS "unit;render")

# Picking: rays through the picture against meshes and boxes (no OpenGL).
add_executable(tst_picking tst_picking.cpp)
set_target_properties(tst_picking PROPERTIES AUTOMOC ON)
target_link_libraries(tst_picking PRIVATE renderer Qt6::Test)
add_test(NAME picking COMMAND tst_picking)
set_tests_properties(picking PROPERTIES LABELS "unit;render")

# Scene bounds: the world box of meshes, placeholder boxes and geoms, worked out by hand.
add_executable(tst_bounds tst_bounds.cpp)
set_target_properties(tst_bounds PROPERTIES AUTOMOC ON)
target_link_libraries(tst_bounds PRIVATE renderer Qt6::Test)
add_test(NAME renderer_bounds COMMAND tst_bounds)
set_tests_properties(renderer_bounds PROPERTIES LABELS "unit;render")
