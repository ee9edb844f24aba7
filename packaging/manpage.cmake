# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the oceanrl(1) man page with help2man from `oceanrl --help`, with one section per
# command from `oceanrl COMMAND --help`. Run by the build (packaging/Install.cmake):
#   cmake -DEXE=... -DHELP2MAN=... -DGZIP=... -DOUT=.../oceanrl.1 -DVERSION=... -DDATADIR=... -P
execute_process(COMMAND ${EXE} --help OUTPUT_VARIABLE usage RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "`${EXE} --help` failed (${rc})")
endif()
# The commands are the indented words under "commands:".
string(REGEX REPLACE ".*\ncommands:\n" "" listing "${usage}")
string(REGEX REPLACE "\n\n.*" "" listing "${listing}")
string(REPLACE "\n" ";" lines "${listing}")
set(include "[COMMANDS]\n")
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^  ([a-z]+) ")
    continue()
  endif()
  set(name ${CMAKE_MATCH_1})
  execute_process(COMMAND ${EXE} ${name} --help OUTPUT_VARIABLE text ERROR_QUIET
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    continue()  # a command this build lacks (OCEANRL_GUI=OFF: render)
  endif()
  # roff: backslashes are escaped, a line starting with . or ' is protected.
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  string(APPEND include ".SS \"oceanrl ${name}\"\n.nf\n${text}.fi\n")
endforeach()
string(APPEND include "[EXIT STATUS]\n"
  "0 on success; 1 when a data file, a setting or the mission cannot work, or when a build "
  "without the desktop app (OCEANRL_GUI=OFF) is asked for a picture; 2 for a mistyped "
  "command line; 130 when interrupted.\n"
  "[FILES]\n"
  ".TP\n.I ~/.config/oceanrl/oceanrl.conf\nthe desktop app's saved state (settings, last data "
  "file and study, window); \\fB--clean-start\\fR moves it aside to "
  "oceanrl.conf.backup-YYYYMMDD-HHMMSS, as does Start clean when a start did not finish "
  "(oceanrl.starting is left beside it while the app reopens its last state)\n"
  ".TP\n.I ${DATADIR}/data\nthe bundled ocean-current files (provenance and licences in "
  "the package's data-README.md and copyright files)\n"
  ".TP\n.I ${DATADIR}/sweeps\nthe bundled study presets (\\fBsweep --preset\\fR)\n"
  ".TP\n.I ${DATADIR}/scripts\nSlurm job-array and GNU parallel scripts for studies\n")
get_filename_component(dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${dir}")
file(WRITE "${OUT}.include" "${include}")
execute_process(COMMAND ${HELP2MAN} --no-info --section=1 --version-string=${VERSION}
    "--name=learn to navigate an AUV on real ocean currents" --include=${OUT}.include
    --output=${OUT} ${EXE}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed (${rc})")
endif()
if(GZIP)
  execute_process(COMMAND ${GZIP} -9nf ${OUT} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip ${OUT} failed (${rc})")
  endif()
endif()
