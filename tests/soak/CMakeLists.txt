# SPDX-License-Identifier: GPL-3.0-or-later
# Soak test: a long run of the shared chimpanzee model in its own process (labels slow, soak).
add_executable(tst_soak tst_soak.cpp)
set_target_properties(tst_soak PROPERTIES AUTOMOC ON)
target_link_libraries(tst_soak PRIVATE simcore_meshes Qt6::Test)
target_compile_definitions(tst_soak PRIVATE GAITSYM_SHARED_DIR="${GAITSYM_SHARED_DIR}"
                                            GAITSYM_SANITIZED=$<BOOL:${GAITSYM_SANITIZE}>)
add_test(NAME soak_chimpanzee COMMAND tst_soak)
# In the sanitizer build the 200,001 steps take over Qt Test's default five minutes per function.
set_tests_properties(soak_chimpanzee PROPERTIES LABELS "slow;soak" TIMEOUT 1200
    ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=1100000")
