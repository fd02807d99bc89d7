# One golden-image case: renders a headless frame and compares it with the
# committed PNG (or, with -DUPDATE=ON, replaces that PNG).
#   -DTRIBBLES=<exe> -DIMAGE_TOOL=<exe> -DNAME=<case> -DARGS=<|-separated arguments>
#   -DGOLDEN_DIR=<dir> -DOUT_DIR=<dir> [-DUPDATE=ON]
include("${CMAKE_CURRENT_LIST_DIR}/run_tribbles.cmake")
string(REPLACE "|" ";" ARGS "${ARGS}")
file(MAKE_DIRECTORY "${OUT_DIR}")
set(actual "${OUT_DIR}/${NAME}.png")
if(UPDATE)
  set(actual "${GOLDEN_DIR}/${NAME}.png")
endif()
run_tribbles_headless(600 ${ARGS} --screenshot "${actual}")
if(UPDATE)
  message(STATUS "wrote ${actual}")
  return()
endif()
if(NOT EXISTS "${GOLDEN_DIR}/${NAME}.png")
  message(FATAL_ERROR "no golden image ${GOLDEN_DIR}/${NAME}.png: run `cmake --build <build> --target update-goldens`")
endif()
execute_process(COMMAND "${IMAGE_TOOL}" compare "${GOLDEN_DIR}/${NAME}.png" "${actual}" "${OUT_DIR}/${NAME}.diff.png"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME} differs from its golden image")
endif()
