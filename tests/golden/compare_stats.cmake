# Runs tribbles headless twice and checks that a --stats key of the first run
# is below the same key of the second.
#   -DTRIBBLES=<exe> -DFIRST=<|-separated args> -DSECOND=<|-separated args>
#   -DKEY=<dotted key> -DOUT=<folder>
include("${CMAKE_CURRENT_LIST_DIR}/run_tribbles.cmake")
string(REPLACE "|" ";" FIRST "${FIRST}")
string(REPLACE "|" ";" SECOND "${SECOND}")
string(REPLACE "." ";" keys "${KEY}")
file(MAKE_DIRECTORY "${OUT}")
foreach(run FIRST SECOND)
  run_tribbles_headless(600 ${${run}} --stats "${OUT}/${run}.json")
  file(READ "${OUT}/${run}.json" json)
  string(JSON value_${run} GET "${json}" ${keys})
endforeach()
message(STATUS "${KEY}: first run ${value_FIRST}, second run ${value_SECOND}")
if(NOT value_FIRST LESS value_SECOND)
  message(FATAL_ERROR "${KEY} of the first run (${value_FIRST}) is not below the second's (${value_SECOND})")
endif()
