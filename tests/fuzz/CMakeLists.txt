# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets: the libFuzzer executables are built only with clang and the sanitizers (the
# build-asan tree) and run by tools/test.sh for a fixed number of runs from a fixed seed and the
# committed corpus. In every build, plain replay executables (the same target functions with a
# small main) run the regression corpus of past findings and the seed corpora.
add_library(fuzz_mutator STATIC ModelMutator.cpp)
target_link_libraries(fuzz_mutator PUBLIC simcore)
target_compile_definitions(fuzz_mutator PRIVATE
    GAITSYM_FUZZ_SEED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/seeds"
    GAITSYM_FUZZ_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples/walker")
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND GAITSYM_SANITIZE)
    target_compile_options(fuzz_mutator PRIVATE -fsanitize=fuzzer-no-link)
endif()

add_executable(fuzz_replay_loader fuzz_loader.cpp fuzz_replay.cpp)
target_link_libraries(fuzz_replay_loader PRIVATE simcore_meshes)
add_executable(fuzz_replay_mutate fuzz_mutate.cpp fuzz_replay.cpp)
target_link_libraries(fuzz_replay_mutate PRIVATE fuzz_mutator simcore_meshes)

foreach(target loader mutate)
    add_test(NAME fuzz_regression_${target}
             COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/regression/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_regression_${target} PROPERTIES LABELS "fuzz" TIMEOUT 600)
endforeach()

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND GAITSYM_SANITIZE)
    add_executable(fuzz_loader fuzz_loader.cpp)
    target_compile_options(fuzz_loader PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_loader PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_loader PRIVATE simcore_meshes)

    add_executable(fuzz_mutate fuzz_mutate.cpp)
    target_compile_options(fuzz_mutate PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_mutate PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_mutate PRIVATE fuzz_mutator simcore_meshes)
endif()
