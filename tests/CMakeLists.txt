# SPDX-License-Identifier: GPL-3.0-or-later
# Test suites: one Qt Test executable per module, registered with CTest.
set(GAITSYM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "The project's shared folder (specification, reference cases, models)")

add_subdirectory(simcore)
add_subdirectory(cli)
add_subdirectory(renderer)
add_subdirectory(gui)
add_subdirectory(bench)
add_subdirectory(fuzz)
add_subdirectory(soak)
add_subdirectory(packaging)

# Every source file names its licence (GPL-3.0-or-later) in an SPDX line.
if(Python3_Interpreter_FOUND)
    add_test(NAME spdx COMMAND ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/tools/check-spdx.py")
    set_tests_properties(spdx PROPERTIES LABELS "unit")
endif()
