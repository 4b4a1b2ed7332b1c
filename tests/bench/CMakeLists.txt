# Benchmarks: programs that print figures. They are built with everything but never run as tests.
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE simcore)
target_compile_definitions(bench_step PRIVATE GAITSYM_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
add_executable(bench_muscles bench_muscles.cpp)
target_link_libraries(bench_muscles PRIVATE simcore)
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE simcore renderer)
target_compile_definitions(bench_render PRIVATE GAITSYM_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
