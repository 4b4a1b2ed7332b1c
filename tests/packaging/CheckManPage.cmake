# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DPROGRAM=EXE -DWORDS="SUBCOMMAND" -DMAN=PAGE.1 -P CheckManPage.cmake
# Runs `EXE [WORDS] --help` and fails when an option it names (-x, --long-name) is missing from
# the man page, that is when the page is out of step with --help or help2man lost a line.
execute_process(COMMAND ${PROGRAM} ${WORDS} --help OUTPUT_VARIABLE help RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} ${WORDS} --help exited with ${status}")
endif()
if(NOT EXISTS "${MAN}")
    message(FATAL_ERROR "no man page ${MAN}")
endif()
file(READ "${MAN}" man)
# The page's text without troff's escapes: \- is a dash; \fB, \fI, \fR, \fP change the font;
# \, and \/ are italic corrections.
string(REPLACE "\\-" "-" man "${man}")
string(REGEX REPLACE "\\\\f[BIRP]" "" man "${man}")
string(REGEX REPLACE "\\\\[,/]" "" man "${man}")

# An option starts a word, or follows a comma or a bracket.
string(REGEX REPLACE "[],()[]" " " words "${help}")
string(REGEX MATCHALL "[ \n]--?[A-Za-z][A-Za-z0-9-]*" tokens "\n${words}")
set(options)
foreach(token IN LISTS tokens)
    string(SUBSTRING "${token}" 1 -1 option)
    list(APPEND options "${option}")
endforeach()
list(REMOVE_DUPLICATES options)
list(LENGTH options count)
if(count LESS 3)
    message(FATAL_ERROR "only ${count} options found in --help: ${options}")
endif()
set(missing)
foreach(option IN LISTS options)
    # The option as a word of its own (-c is not found inside --config).
    string(REGEX MATCH "(^|[^A-Za-z0-9-])${option}([^A-Za-z0-9-]|$)" found "${man}")
    if(NOT found)
        list(APPEND missing "${option}")
    endif()
endforeach()
if(missing)
    message(FATAL_ERROR "${MAN} lacks these options of --help: ${missing}")
endif()
message(STATUS "${MAN}: all ${count} options of --help are in the page")
