# `tribbles --beats TRACK` scores at least MIN_F against the true beats.
#   -DTRIBBLES=<exe> -DSCORE=<beat_score exe> -DTRACK=<ogg> -DTRUTH=<txt> -DOUT=<txt> -DMIN_F=<f>
execute_process(COMMAND ${CMAKE_COMMAND} -E env TRIBBLES_CACHE_DIR=${OUT}.cache "${TRIBBLES}" --beats "${TRACK}"
  OUTPUT_FILE "${OUT}" RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tribbles --beats failed (${rc}): ${err}")
endif()
execute_process(COMMAND "${SCORE}" "${OUT}" "${TRUTH}" "${MIN_F}" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "--beats scores below ${MIN_F}: ${out}")
endif()
