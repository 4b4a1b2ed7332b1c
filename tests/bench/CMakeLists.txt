# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks: programs that print figures. They are built with everything but never run as tests.
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE simcore_meshes)
target_compile_definitions(bench_step PRIVATE GAITSYM_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
add_executable(bench_muscles bench_muscles.cpp)
target_link_libraries(bench_muscles PRIVATE simcore_meshes)
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE simcore_meshes renderer)
target_compile_definitions(bench_render PRIVATE GAITSYM_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
if(TARGET gaitsym_gui_lib)
    add_executable(bench_gui bench_gui.cpp)
    target_link_libraries(bench_gui PRIVATE gaitsym_gui_lib simcore_meshes Qt6::Test)
    target_compile_definitions(bench_gui PRIVATE GAITSYM_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
endif()
# gaitsym as a whole process against a baseline binary (tools/bench-process.sh runs it).
add_executable(bench_process bench_process.cpp)
target_link_libraries(bench_process PRIVATE Qt6::Core)
# gaitsym batch with worker processes and MPI ranks, and where an evaluation's time goes
# (tools/bench-batch.sh runs it).
add_executable(bench_batch bench_batch.cpp)
target_link_libraries(bench_batch PRIVATE simcore_batch simcore_meshes)
# gaitsym optimise with 1 and 2 worker processes, and the optimiser's own share of a generation
# (tools/bench-optimise.sh runs it).
add_executable(bench_optimise bench_optimise.cpp)
target_link_libraries(bench_optimise PRIVATE Qt6::Core)
target_include_directories(bench_optimise PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
