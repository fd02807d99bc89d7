# Runs tribbles headless twice and checks that a --stats key of the first run
# is below the same key of the second.
#   -DTRIBBLES=<exe> -DFIRST=<|-separated args> -DSECOND=<|-separated args>
#   -DKEY=<dotted key> -DOUT=<folder>
string(REPLACE "|" ";" FIRST "${FIRST}")
string(REPLACE "|" ";" SECOND "${SECOND}")
string(REPLACE "." ";" keys "${KEY}")
file(MAKE_DIRECTORY "${OUT}")
foreach(run FIRST SECOND)
  execute_process(COMMAND "${TRIBBLES}" --headless --no-music ${${run}} --stats "${OUT}/${run}.json"
    RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 600)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tribbles failed (${rc}): ${err}")
  endif()
  file(READ "${OUT}/${run}.json" json)
  string(JSON value_${run} GET "${json}" ${keys})
endforeach()
message(STATUS "${KEY}: first run ${value_FIRST}, second run ${value_SECOND}")
if(NOT value_FIRST LESS value_SECOND)
  message(FATAL_ERROR "${KEY} of the first run (${value_FIRST}) is not below the second's (${value_SECOND})")
endif()
