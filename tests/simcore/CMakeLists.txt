# SPDX-License-Identifier: GPL-3.0-or-later
# simcore tests: one executable running every test class of the module.
add_executable(tst_simcore
    ${PROJECT_SOURCE_DIR}/tests/common/RegistryMain.cpp
    tst_dynamics.cpp
    tst_joints.cpp
    tst_contacts.cpp
    tst_parser.cpp
    tst_modelstate.cpp
    tst_measuring.cpp
    tst_straps.cpp
    tst_drivers.cpp
    tst_muscles.cpp
    tst_massproperties.cpp
    tst_sanity.cpp
    tst_mirror.cpp
    tst_posing.cpp
    tst_limits.cpp
    tst_outputpaths.cpp
    tst_plausibility.cpp
    tst_attributeschema.cpp
    tst_references.cpp
    tst_expression.cpp
    tst_genometemplate.cpp
    tst_genomefile.cpp
    tst_batchresults.cpp
)
set_target_properties(tst_simcore PROPERTIES AUTOMOC ON)
target_include_directories(tst_simcore PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(tst_simcore PRIVATE simcore_batch simcore_meshes Qt6::Test)
target_compile_definitions(tst_simcore PRIVATE GAITSYM_SHARED_DIR="${GAITSYM_SHARED_DIR}")
add_test(NAME simcore COMMAND tst_simcore)
set_tests_properties(simcore PROPERTIES LABELS "unit")
