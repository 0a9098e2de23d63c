# Writes a help2man include file whose DESCRIPTION is PROGRAM's --help output as it appears in
# a terminal (no-fill roff): softcpm-cli's usage is laid out in columns that help2man's own
# parsing would tear apart. Run at build time, so the page follows the program.
#   cmake -DPROGRAM=<executable> -DOUTPUT=<file.h2m> -P HelpAsManSection.cmake
if(NOT PROGRAM OR NOT OUTPUT)
  message(FATAL_ERROR "usage: cmake -DPROGRAM=<executable> -DOUTPUT=<file.h2m> -P HelpAsManSection.cmake")
endif()
execute_process(COMMAND "${PROGRAM}" --help RESULT_VARIABLE rc OUTPUT_VARIABLE help ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR help STREQUAL "")
  message(FATAL_ERROR "${PROGRAM} --help failed (${rc}): ${err}")
endif()
# roff: a backslash is \e, a minus \-, and a line may not start with a control character.
string(REPLACE "\\" "\\e" help "${help}")
string(REPLACE "-" "\\-" help "${help}")
string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" help "${help}")
file(WRITE "${OUTPUT}" "[=DESCRIPTION]\n.nf\n${help}.fi\n")
