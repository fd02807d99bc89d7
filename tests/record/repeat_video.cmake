# Two identical headless recordings give identical video frames: both files
# are decoded and the MD5 of every decoded frame compared (ffmpeg framemd5).
#   -DCOMMAND=<;-list, tribbles and its args, without --record> -DOUT=<folder> -DEXT=<.mp4|.webm>
#   -DFRAMES=<n>
find_program(FFMPEG ffmpeg REQUIRED)
file(MAKE_DIRECTORY "${OUT}")
foreach(run 1 2)
  set(video "${OUT}/repeat_${run}${EXT}")
  file(REMOVE "${video}")
  execute_process(COMMAND ${COMMAND} --record "${video}" RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 600)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run ${run} exited ${rc}: ${err}")
  endif()
  execute_process(COMMAND ${FFMPEG} -v error -i "${video}" -map 0:v -f framemd5 -
    RESULT_VARIABLE rc OUTPUT_VARIABLE md5_${run} ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ffmpeg cannot decode ${video}: ${err}")
  endif()
  string(REGEX REPLACE "#[^\n]*\n" "" md5_${run} "${md5_${run}}") # the header names the file
  string(REGEX MATCHALL "\n" lines "\n${md5_${run}}")
endforeach()
list(LENGTH lines frames)
math(EXPR frames "${frames} - 1")
if(NOT frames EQUAL FRAMES)
  message(FATAL_ERROR "${frames} frames decoded, expected ${FRAMES}:\n${md5_1}")
endif()
if(NOT md5_1 STREQUAL md5_2)
  message(FATAL_ERROR "the two runs decode to different frames:\n${md5_1}\n---\n${md5_2}")
endif()
message(STATUS "${frames} decoded frames identical in both runs")
