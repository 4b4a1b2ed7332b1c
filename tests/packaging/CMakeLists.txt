# SPDX-License-Identifier: GPL-3.0-or-later
# Packaging tests: each man page (made by help2man at build time) carries every option of the
# --help it was made from.
if(GAITSYM_MAN_PAGES)
    set(man_dir ${CMAKE_BINARY_DIR}/packaging/man)
    # PAGE, PROGRAM, then the words before --help.
    function(gaitsym_man_page_test page program)
        add_test(NAME manPageListsEveryOptionOfHelp.${page}
            COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> "-DWORDS=${ARGN}"
                    -DMAN=${man_dir}/${page}.1 -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckManPage.cmake)
        # --help of the desktop application needs no display.
        set_tests_properties(manPageListsEveryOptionOfHelp.${page} PROPERTIES
            LABELS packaging ENVIRONMENT "QT_QPA_PLATFORM=;DISPLAY=")
    endfunction()
    gaitsym_man_page_test(gaitsym gaitsym)
    foreach(sub IN LISTS GAITSYM_CLI_SUBCOMMANDS)
        gaitsym_man_page_test(gaitsym-${sub} gaitsym ${sub})
    endforeach()
    if(TARGET gaitsym-gui)
        gaitsym_man_page_test(gaitsym-gui gaitsym-gui)
    endif()
endif()
