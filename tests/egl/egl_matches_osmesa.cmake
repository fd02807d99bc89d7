# The same command through EGL and through OSMesa: both run, the EGL frame
# matches the OSMesa one within the stated tolerance (PSNR >= 45 dB, at most
# 0.1% of pixels off by more than 8/255), and --stats names the EGL context.
#   -DTRIBBLES=<exe> -DIMAGE_TOOL=<exe> -DCHECK_STATS=<check_stats.cmake> -DOUT_DIR=<dir>
# Prints "EGL unavailable here" (the test is then skipped) where EGL cannot start.
file(MAKE_DIRECTORY "${OUT_DIR}")
set(args --frames 30 --size 320x180)
foreach(api egl osmesa)
  execute_process(COMMAND "${TRIBBLES}" --headless=${api} ${args} --screenshot "${OUT_DIR}/${api}.png"
                          --stats "${OUT_DIR}/${api}.json"
    RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 600)
  if(api STREQUAL "egl" AND NOT rc EQUAL 0 AND err MATCHES "EGL cannot start")
    message("EGL unavailable here: ${err}")
    return()
  endif()
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "--headless=${api} failed (${rc}): ${err}")
  endif()
endforeach()
execute_process(COMMAND "${IMAGE_TOOL}" compare "${OUT_DIR}/osmesa.png" "${OUT_DIR}/egl.png" "${OUT_DIR}/diff.png"
                        45 0.001 8
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("EGL against OSMesa: ${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the EGL frame does not match the OSMesa frame of the same command")
endif()
# Mesa's surfaceless display draws the same frame as its device display.
execute_process(COMMAND ${CMAKE_COMMAND} -E env TRIBBLES_EGL_DISPLAY=surfaceless
                        "${TRIBBLES}" --headless=egl ${args} --screenshot "${OUT_DIR}/surfaceless.png"
  RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 600)
if(rc EQUAL 0)
  execute_process(COMMAND "${IMAGE_TOOL}" identical "${OUT_DIR}/egl.png" "${OUT_DIR}/surfaceless.png" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "EGL's surfaceless display drew a different frame from its first display")
  endif()
  message("surfaceless display: the identical frame")
else()
  message("no surfaceless display here (${err}): only the first display was checked")
endif()
file(READ "${OUT_DIR}/egl.json" json)
string(JSON renderer GET "${json}" renderer)
set(expect "platform=^egl$" "context=^EGL 1\\.[0-9]+ " "frames=^30$" "gl_errors=^0$")
if(renderer MATCHES "llvmpipe")
  list(APPEND expect "gpu_ms=^$" "gpu_ms_reason=llvmpipe is a software rasterizer")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} "-DOUT=${OUT_DIR}/egl.json" "-DEXPECT=${expect}" -P "${CHECK_STATS}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the EGL run's stats are not what they should be")
endif()
