# SPDX-License-Identifier: GPL-3.0-or-later
# Command-line tests: gaitsym run as scripts run it, and GaitSym 2014's reference outputs.
# The bundled examples' expected scores (the hopper is the default model).
foreach(example hopper walker)
    set(file "${PROJECT_SOURCE_DIR}/resources/examples/walker/${example}_expected_score.txt")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
    file(READ "${file}" score)
    string(STRIP "${score}" score)
    string(TOUPPER "${example}" upper)
    set(GAITSYM_${upper}_SCORE "${score}")
endforeach()
add_executable(tst_cli ${PROJECT_SOURCE_DIR}/tests/common/RegistryMain.cpp tst_cli.cpp
    tst_process.cpp tst_modelpaths.cpp tst_checks.cpp tst_genome.cpp tst_batch.cpp
    tst_optimise.cpp)
set_target_properties(tst_cli PROPERTIES AUTOMOC ON)
target_include_directories(tst_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(tst_cli PRIVATE Qt6::Core Qt6::Gui Qt6::Test)
target_compile_definitions(tst_cli PRIVATE
    GAITSYM_BINARY="$<TARGET_FILE:gaitsym>"
    GAITSYM_BUILD_DIR="${CMAKE_BINARY_DIR}"
    GAITSYM_CMAKE_COMMAND="${CMAKE_COMMAND}"
    GAITSYM_PENDULUM="${PROJECT_SOURCE_DIR}/tests/bench/models/pendulum.xml"
    GAITSYM_MALFORMED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/malformed"
    GAITSYM_HOPPER_SCORE="${GAITSYM_HOPPER_SCORE}"
    GAITSYM_WALKER_SCORE="${GAITSYM_WALKER_SCORE}"
    GAITSYM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples/walker"
    GAITSYM_SHARED_DIR="${GAITSYM_SHARED_DIR}"
    GAITSYM_SANITIZED=$<BOOL:${GAITSYM_SANITIZE}>)
add_dependencies(tst_cli gaitsym)
add_test(NAME cli COMMAND tst_cli)
set_tests_properties(cli PROPERTIES LABELS "cli")

# GaitSym 2014's own outputs for the reference models (../shared/reference).
set(GAITSYM_REFERENCE_CASES double_pendulum_relative contact_sphere_bounce muscle_ma_cyclic
    kinematic_match)
if(EXISTS "${GAITSYM_SHARED_DIR}/reference/compare.py" AND Python3_Interpreter_FOUND)
    foreach(case IN LISTS GAITSYM_REFERENCE_CASES)
        add_test(NAME reference_${case}
                 COMMAND ${Python3_EXECUTABLE} "${GAITSYM_SHARED_DIR}/reference/compare.py"
                         --bin $<TARGET_FILE:gaitsym> ${case})
        set_tests_properties(reference_${case} PROPERTIES LABELS "reference")
    endforeach()
else()
    message(WARNING "The reference cases (${GAITSYM_SHARED_DIR}/reference) or python3 are "
                    "missing: the comparison with GaitSym 2014 is not part of this test run")
endif()
