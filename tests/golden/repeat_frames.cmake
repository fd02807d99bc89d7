# Two identical headless runs with every frame recorded: each frame of one run
# has the same pixels as the same frame of the other, and the view moved
# (the first and last frames differ), so "identical" is not a still image.
#   -DTRIBBLES=<exe> -DIMAGE_TOOL=<exe> -DARGS=<|-separated arguments> -DOUT_DIR=<dir>
string(REPLACE "|" ";" ARGS "${ARGS}")
file(REMOVE_RECURSE "${OUT_DIR}")
foreach(run a b)
  file(MAKE_DIRECTORY "${OUT_DIR}/${run}")
  execute_process(COMMAND "${TRIBBLES}" --headless --no-music ${ARGS} --record "${OUT_DIR}/${run}"
    RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 600)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tribbles failed (${rc}): ${err}")
  endif()
endforeach()
file(GLOB frames RELATIVE "${OUT_DIR}/a" "${OUT_DIR}/a/*.png")
list(LENGTH frames count)
if(count LESS 2)
  message(FATAL_ERROR "only ${count} frames were recorded")
endif()
list(SORT frames)
foreach(frame IN LISTS frames)
  execute_process(COMMAND "${IMAGE_TOOL}" identical "${OUT_DIR}/a/${frame}" "${OUT_DIR}/b/${frame}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the two runs differ at ${frame}: ${out}")
  endif()
endforeach()
list(GET frames 0 first)
list(GET frames -1 last)
execute_process(COMMAND "${IMAGE_TOOL}" differ "${OUT_DIR}/a/${first}" "${OUT_DIR}/a/${last}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${first} and ${last} are the same picture (or unreadable, ${rc}): the view did not move")
endif()
message(STATUS "${count} frames identical in both runs")
