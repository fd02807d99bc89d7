# Recording (src/record): videos read back with ffprobe / ffmpeg (codecs,
# frame count and rate, the music's length and level), the decoded frames
# against the rendered ones, two runs decoding to identical frames, bad
# --record input refused before the first frame (label cli: the sanitizer
# build runs them too), a run stopped by a signal still playable, and F9 /
# Esc in a window.
add_executable(tribbles_record_tests record_test.cpp)
target_link_libraries(tribbles_record_tests PRIVATE tribbles_record GTest::gtest_main)
target_compile_definitions(tribbles_record_tests PRIVATE TRIBBLES_TEST_ASSETS="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(tribbles_record_tests PROPERTIES LABELS "unit;record" DISCOVERY_TIMEOUT 60)

find_program(FFPROBE ffprobe)
if(NOT FFPROBE)
  message(STATUS "ffprobe missing (Debian's ffmpeg): the recording tests are skipped")
  return()
endif()
set(REC_OUT ${TEST_OUT}/record)
file(MAKE_DIRECTORY ${REC_OUT})
set(T ${TRIBBLES_EXE})

# What the issue asks for, as it asks: 4 s at 30 fps, 640x360, with the music.
foreach(case "mp4;h264;aac" "webm;vp9;opus")
  list(GET case 0 ext)
  list(GET case 1 video)
  list(GET case 2 audio)
  add_test(NAME record.${ext}_streams COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${T};--headless;--frames;120;--fps;30;--size;640x360;--record;${REC_OUT}/out.${ext}"
    -DFILE=${REC_OUT}/out.${ext} -DVIDEO=${video} -DFRAMES=120 -DRATE=30/1 -DAUDIO=${audio} -DSECONDS=4.0
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_video.cmake)
  add_test(NAME record.${ext}_repeats COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${T};--headless;--frames;30;--fps;30;--size;160x90" -DOUT=${REC_OUT}/repeat -DEXT=.${ext}
    -DFRAMES=30 -P ${CMAKE_CURRENT_SOURCE_DIR}/repeat_video.cmake)
  add_test(NAME record.${ext}_matches_frames COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${T};--headless;--size;320x180;--no-music" -DOUT=${REC_OUT}/match_${ext} -DEXT=.${ext}
    -DFRAMES=10 -DIMAGE_TOOL=$<TARGET_FILE:image_tool> -P ${CMAKE_CURRENT_SOURCE_DIR}/matches_frames.cmake)
  set_tests_properties(record.${ext}_streams record.${ext}_repeats record.${ext}_matches_frames
    PROPERTIES LABELS record TIMEOUT 900)
endforeach()
# Matroska carries the mp4's streams; --no-music gives a video only (and says so);
# an odd size loses its last column and row (4:2:0 needs even sides).
add_test(NAME record.mkv_without_music COMMAND ${CMAKE_COMMAND}
  "-DCOMMAND=${T};--headless;--frames;12;--fps;24;--size;161x91;--no-music;--record;${REC_OUT}/silent.mkv"
  -DFILE=${REC_OUT}/silent.mkv -DVIDEO=h264 -DFRAMES=12 -DRATE=24/1 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_video.cmake)
set_tests_properties(record.mkv_without_music PROPERTIES LABELS record)

# Bad input: one line, the exit status of a bad value (2) or of a runtime
# failure (1), before the first frame (an hour of frames asked for), and no
# file left behind.
function(record_bad_input name exit_code stderr_regex no_file)
  add_test(NAME record.bad_${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${ARGN}" -DEXIT=${exit_code} "-DSTDERR=${stderr_regex}" -DONE_LINE=ON
            "-DNO_FILE=${no_file}" -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
  set_tests_properties(record.bad_${name} PROPERTIES LABELS "cli;record" TIMEOUT 180)
endfunction()
set(HOUR --headless --no-music --size 64x36 --frames 1000000000)
record_bad_input(unknown_container 2 "unknown container '.avi'.*mp4, .mkv or .webm" ${REC_OUT}/x.avi
  ${T} ${HOUR} --record ${REC_OUT}/x.avi)
record_bad_input(with_bench 2 "--record does not apply to --bench" "" ${T} --bench --record ${REC_OUT}/b.mp4)
record_bad_input(unwritable 1 "cannot write /nonexistent/out.mp4" "" ${T} ${HOUR} --record /nonexistent/out.mp4)
record_bad_input(too_small 1 "at least 2x2 pixels" ${REC_OUT}/tiny.webm
  ${T} --headless --no-music --size 1x1 --frames 1000000000 --record ${REC_OUT}/tiny.webm)
# A write that fails midway (a file-size limit of 4 blocks, EFBIG): one line,
# exit 1, and the half-written video removed.
record_bad_input(too_large 1 "cannot write .*big.mp4: File too large" ${REC_OUT}/big.mp4
  sh -c "ulimit -f 4 && exec \"$@\"" sh ${T} --headless --size 320x180 --frames 30 --record ${REC_OUT}/big.mp4)

# Stopped by a signal: still a file ffprobe reads, with both streams.
foreach(signal TERM INT)
  add_test(NAME record.stopped_by_sig${signal}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stopped_run.sh ${T} ${REC_OUT}/stopped_${signal}.mp4 ${signal})
  set_tests_properties(record.stopped_by_sig${signal} PROPERTIES LABELS "cli;record" TIMEOUT 180)
endforeach()

find_program(XVFB Xvfb)
find_program(XDOTOOL xdotool)
if(XVFB AND XDOTOOL)
  add_test(NAME window.record_f9_escape COMMAND ${PROJECT_SOURCE_DIR}/tests/reliability/with_xvfb.sh
    ${CMAKE_CURRENT_SOURCE_DIR}/window_record.sh ${T} ${REC_OUT}/window)
  set_tests_properties(window.record_f9_escape PROPERTIES LABELS "window;record" TIMEOUT 180 RUN_SERIAL ON
    SKIP_RETURN_CODE 77)
endif()
