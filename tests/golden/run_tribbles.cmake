# Included by the golden scripts: run_tribbles_headless(TIMEOUT ARG...) runs
# `${TRIBBLES} --headless --no-music ARG...` and stops the script with
# tribbles' stderr when it does not exit 0.
function(run_tribbles_headless timeout)
  execute_process(COMMAND "${TRIBBLES}" --headless --no-music ${ARGN}
    RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT ${timeout})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tribbles failed (${rc}): ${err}")
  endif()
endfunction()
