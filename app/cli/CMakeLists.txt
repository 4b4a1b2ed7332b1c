# gaitsym: the command-line program.
add_library(gaitsym_cli_options STATIC CommandLine.cpp)
target_link_libraries(gaitsym_cli_options PUBLIC simcore)
target_include_directories(gaitsym_cli_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(gaitsym main.cpp FrameOutput.cpp)
target_link_libraries(gaitsym PRIVATE gaitsym_cli_options simcore renderer)
target_compile_definitions(gaitsym PRIVATE
    GAITSYM_VERSION="${PROJECT_VERSION}"
    GAITSYM_ODE_VERSION="${ODE_VERSION}"
    GAITSYM_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
install(TARGETS gaitsym RUNTIME DESTINATION bin)
