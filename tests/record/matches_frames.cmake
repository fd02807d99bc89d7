# The video shows the frames the demo rendered: the same headless run
# recorded as PNGs and as a video; the last frame decoded from the video
# must match its PNG up to the encoder's loss (a flipped frame scores 13 dB,
# a limited/full range mix-up 25 dB, the encoders 36-38 dB at crf 20 / 32).
#   -DCOMMAND=<;-list> -DOUT=<folder> -DEXT=<.mp4|.webm> -DFRAMES=<n> -DIMAGE_TOOL=<exe>
find_program(FFMPEG ffmpeg REQUIRED)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(video "${OUT}/video${EXT}")
foreach(target "${OUT}/frames" "${video}")
  execute_process(COMMAND ${COMMAND} --frames ${FRAMES} --record "${target}" RESULT_VARIABLE rc ERROR_VARIABLE err
    TIMEOUT 600)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "--record ${target} exited ${rc}: ${err}")
  endif()
endforeach()
math(EXPR last "${FRAMES} - 1")
execute_process(COMMAND ${FFMPEG} -v error -y -i "${video}" -vf "select=eq(n\\,${last})" -frames:v 1 -pix_fmt rgba
  "${OUT}/decoded.png" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ffmpeg cannot decode ${video}: ${err}")
endif()
string(LENGTH "000000${last}" len)
math(EXPR cut "${len} - 6")
string(SUBSTRING "000000${last}" ${cut} 6 number)
execute_process(COMMAND ${IMAGE_TOOL} compare "${OUT}/frames/frame_${number}.png" "${OUT}/decoded.png"
  "${OUT}/diff.png" 32 1 8 RESULT_VARIABLE rc OUTPUT_VARIABLE report ERROR_VARIABLE err)
message(STATUS "${report}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the decoded frame differs from the rendered one: ${report}${err}")
endif()
