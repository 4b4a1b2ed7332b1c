# SPDX-License-Identifier: GPL-3.0-or-later
# Installing and packaging: the examples, the documentation and the licence, the desktop
# integration (.desktop file, MIME type, AppStream metainfo, icons), the man pages made from the
# programs' --help by help2man, and CPack's .deb. The programs and the run-time modules are
# installed by the install() rules beside their targets.

set(GAITSYM_INSTALL_DOC_DIR "${CMAKE_INSTALL_DATAROOTDIR}/doc/gaitsym")

# The project's own example models and their meshes, in the data folder the programs look in.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/examples/walker
                  ${PROJECT_SOURCE_DIR}/resources/examples/biped
        DESTINATION ${GAITSYM_INSTALL_DATA_DIR}/examples)

# The README and docs/ keep their relative links; the copyright file says where the GPL's text is.
install(FILES ${PROJECT_SOURCE_DIR}/README.md copyright DESTINATION ${GAITSYM_INSTALL_DOC_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${GAITSYM_INSTALL_DOC_DIR})

# Desktop integration.
set(GAITSYM_RELEASE_DATE "2026-12-22")
configure_file(${GAITSYM_DESKTOP_ID}.metainfo.xml.in
               ${CMAKE_CURRENT_BINARY_DIR}/${GAITSYM_DESKTOP_ID}.metainfo.xml @ONLY)
install(FILES ${GAITSYM_DESKTOP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/applications)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${GAITSYM_DESKTOP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/metainfo)
install(FILES gaitsym-mime.xml DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/mime/packages
        RENAME gaitsym.xml)
foreach(size IN LISTS GAITSYM_ICON_SIZES)
    install(FILES icons/hicolor/${size}x${size}/apps/${GAITSYM_DESKTOP_ID}.png
            DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES icons/hicolor/scalable/apps/${GAITSYM_DESKTOP_ID}.svg
        DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/icons/hicolor/scalable/apps)

# Man pages, from --help at build time: gaitsym(1), one page per subcommand (gaitsym-batch(1),
# ...: a subcommand is one more word in GAITSYM_CLI_SUBCOMMANDS, and `gaitsym WORD --help` its
# text) and gaitsym-gui(1). packaging/man/PAGE.h2m adds a page's NAME and other sections.
set(GAITSYM_CLI_SUBCOMMANDS batch optimise)
find_program(HELP2MAN help2man)
if(HELP2MAN AND NOT GAITSYM_SANITIZE)
    set(man_dir ${CMAKE_CURRENT_BINARY_DIR}/man)
    file(MAKE_DIRECTORY ${man_dir})
    set(GAITSYM_MAN_PAGES)
    # PAGE: the page's name; PROGRAM: the target run; ARGS: the words before --help.
    function(gaitsym_man_page page program)
        set(help "--help")
        if(ARGN)
            list(JOIN ARGN " " words)
            set(help "${words} --help")
        endif()
        set(out ${man_dir}/${page}.1)
        add_custom_command(OUTPUT ${out}
            COMMAND ${HELP2MAN} --no-info --section=1 --manual "GaitSym"
                    --source "GaitSym ${PROJECT_VERSION}"
                    "--version-string=${page} ${PROJECT_VERSION}" "--help-option=${help}"
                    --opt-include=${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.h2m
                    --opt-include=${man_dir}/${page}.see-also.h2m
                    --output=${out} $<TARGET_FILE:${program}>
            DEPENDS ${program} ${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.h2m
            COMMENT "Man page ${page}(1) from ${help}"
            VERBATIM)
        set(GAITSYM_MAN_PAGES ${GAITSYM_MAN_PAGES} ${out} PARENT_SCOPE)
    endfunction()

    # Each page points at the others.
    set(all_pages gaitsym)
    foreach(sub IN LISTS GAITSYM_CLI_SUBCOMMANDS)
        list(APPEND all_pages gaitsym-${sub})
    endforeach()
    if(TARGET gaitsym-gui)
        list(APPEND all_pages gaitsym-gui)
    endif()
    foreach(page IN LISTS all_pages)
        set(others ${all_pages})
        list(REMOVE_ITEM others ${page})
        list(TRANSFORM others APPEND "(1)")
        list(JOIN others ", " see_also)
        file(CONFIGURE OUTPUT ${man_dir}/${page}.see-also.h2m
             CONTENT "[SEE ALSO]\n${see_also}\n.PP\nThe documentation in /usr/share/doc/gaitsym \
(or share/doc/gaitsym of the prefix GaitSym was installed to).\n")
        if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.h2m)
            # A new subcommand's page works before it has a file of its own.
            file(CONFIGURE OUTPUT ${man_dir}/${page}.h2m CONTENT "")
        endif()
    endforeach()

    gaitsym_man_page(gaitsym gaitsym)
    foreach(sub IN LISTS GAITSYM_CLI_SUBCOMMANDS)
        gaitsym_man_page(gaitsym-${sub} gaitsym ${sub})
    endforeach()
    if(TARGET gaitsym-gui)
        gaitsym_man_page(gaitsym-gui gaitsym-gui)
    endif()
    add_custom_target(man_pages ALL DEPENDS ${GAITSYM_MAN_PAGES})
    install(FILES ${GAITSYM_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
    set(GAITSYM_MAN_PAGES ${GAITSYM_MAN_PAGES} PARENT_SCOPE)
elseif(NOT GAITSYM_SANITIZE)
    message(WARNING "help2man not found (Debian's help2man): no man pages")
endif()

# The .deb: `cpack` in the build tree (after the build) writes gaitsym_VERSION_ARCH.deb.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "gaitsym")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "The GaitSym project")
set(CPACK_PACKAGE_CONTACT "The GaitSym project <gaitsym@invalid>" CACHE STRING
    "The .deb's Maintainer field")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulate animal and human locomotion with muscles")
# The long description, in lines short enough for apt's display (CPack indents each line).
set(CPACK_PACKAGE_DESCRIPTION [=[
GaitSym simulates animal and human gait with multibody dynamics (the ODE
physics engine): rigid bodies joined by joints, moved by muscles that follow
drivers, touching the ground through contact shapes, all described in one XML
model file (the GaitSym 2014 format).

The command line program gaitsym runs models, genome templates and batches of
them (on a cluster through OpenMPI), and draws pictures and movies without a
display. The desktop application gaitsym-gui builds, runs and shows models.]=])
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
# The libraries the programs and modules link come from dpkg-shlibdeps; the pieces loaded at
# run time that it cannot see are named here: Mesa's OSMesa (drawing without a display), its
# drivers and Qt's platform plugins (the window).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, qt6-qpa-plugins, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ffmpeg, openmpi-bin")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
