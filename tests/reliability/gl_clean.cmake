# Runs the demo with KHR_debug output on (--set gl.debug=1) and fails on any
# GL error or driver message: exit 0, nothing at all on stderr (every KHR_debug
# message but notifications is printed there), gl_errors 0 in the stats.
#   -DCOMMAND=<;-list> -DSTATS=<path> -DCHECK=<check_stats.cmake> [-DENV=...]
file(REMOVE "${STATS}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${ENV} ${COMMAND} --set gl.debug=1 --stats ${STATS}
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET TIMEOUT 300)
string(REPLACE ";" " " shown "${COMMAND}")
if(NOT rc STREQUAL "0" OR NOT err STREQUAL "")
  message(FATAL_ERROR "`${shown}` exited ${rc} with stderr:\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -DOUT=${STATS} "-DEXPECT=gl_errors=^0$" -P ${CHECK} RESULT_VARIABLE rc)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "GL errors in `${shown}`")
endif()
