# Bad input of every kind (issue 9), beyond the flag values in ../CMakeLists.txt:
# outputs that cannot be written are reported before the first frame and
# leave nothing behind; writes that fail at the end (a file-size limit) are
# one line and no half file; an OpenGL too old for 3.3 core; no audio
# device. Every test checks the exit status (docs/design.md) and exactly one
# line on stderr. They carry the label `cli` too, so `ctest -L cli` in the
# sanitizer build runs them all.
set(REL_OUT ${TEST_OUT}/reliability)
file(MAKE_DIRECTORY ${REL_OUT})
file(WRITE ${REL_OUT}/a_file "not a directory\n")
set(XVFB_RUN ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh)
# A file-size limit of N 512-byte blocks (POSIX sh's ulimit unit) for the demo.
set(LIMITED sh -c "ulimit -f $0 && exec \"$@\"")

# bad_input(NAME EXIT STDERR_REGEX [NO_FILE paths...] [ENV NAME=VALUE...] [UNSET_DISPLAY]
#           COMMAND args...)
function(bad_input name exit_code stderr_regex)
  cmake_parse_arguments(B "UNSET_DISPLAY" "" "NO_FILE;ENV;COMMAND" ${ARGN})
  set(extra)
  if(B_UNSET_DISPLAY)
    list(APPEND extra -DUNSET_DISPLAY=ON)
  endif()
  add_test(NAME bad_input.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${B_COMMAND}" -DEXIT=${exit_code} "-DSTDERR=${stderr_regex}" -DONE_LINE=ON
            "-DNO_FILE=${B_NO_FILE}" "-DENV=TRIBBLES_CACHE_DIR=${REL_OUT}/cache;${B_ENV}" ${extra}
            -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
  set_tests_properties(bad_input.${name} PROPERTIES LABELS "cli;reliability" SKIP_RETURN_CODE 77 TIMEOUT 180)
endfunction()

set(T ${TRIBBLES_EXE})
set(HEADLESS ${T} --headless --no-music --size 64x36)

# More flag values (exit 2; the first ones are cli.* in ../CMakeLists.txt).
bad_input(tribbles_negative 2 "--tribbles: '-1'" COMMAND ${T} --tribbles -1)
bad_input(tribbles_huge 2 "--tribbles: '100000'" COMMAND ${T} --tribbles 100000)
bad_input(size_half 2 "--size: '640x'" COMMAND ${T} --size 640x)
bad_input(seed_negative 2 "--seed: '-1'" COMMAND ${T} --seed -1)
bad_input(frames_zero 2 "--frames: '0'" COMMAND ${T} --frames 0)
bad_input(frames_beyond_64_bits 2 "--frames: '99999999999999999999999'" COMMAND ${T} --frames 99999999999999999999999)
bad_input(fps_overflow 2 "--fps: '1e400'" COMMAND ${T} --fps 1e400)
bad_input(set_nan_number 2 "light.speed: 'nan' is not a number" COMMAND ${T} --set light.speed=nan)
bad_input(set_inf_integer 2 "shadow.pcf: 'inf' is not an integer" COMMAND ${T} --set shadow.pcf=inf)
bad_input(set_no_name 2 "expects NAME=VALUE" COMMAND ${T} --set =3)

# An hour of frames asked for: exiting at once proves the check came first.
set(HOUR --frames 1000000000)
bad_input(stats_checked_before_rendering 1 "cannot write /nonexistent/s.json"
  COMMAND ${HEADLESS} ${HOUR} --stats /nonexistent/s.json)
bad_input(screenshot_checked_before_rendering 1 "cannot write /nonexistent/a.png"
  COMMAND ${HEADLESS} ${HOUR} --screenshot /nonexistent/a.png)
bad_input(record_checked_before_rendering 1 "cannot create the --record directory /nonexistent/frames"
  COMMAND ${HEADLESS} ${HOUR} --record /nonexistent/frames)
bad_input(record_is_a_file 1 "cannot create the --record directory .*a_file"
  COMMAND ${HEADLESS} ${HOUR} --record ${REL_OUT}/a_file)
# Writable outputs, then no display: the write probes and the --record folder
# made for the run are gone again.
bad_input(no_display_leaves_no_outputs 1 "cannot open a window" UNSET_DISPLAY
  NO_FILE ${REL_OUT}/nd.json ${REL_OUT}/nd.png ${REL_OUT}/nd_frames
  COMMAND ${T} --frames 1 --stats ${REL_OUT}/nd.json --screenshot ${REL_OUT}/nd.png --record ${REL_OUT}/nd_frames)

# Writes that fail at the end (here a file-size limit, EFBIG; a full disk is
# the same path): one line, exit 1, no half file and no temporary left.
bad_input(screenshot_too_large 1 "cannot write .*big.png: File too large"
  NO_FILE ${REL_OUT}/big.png ${REL_OUT}/big.png.tmp
  COMMAND ${LIMITED} 4 ${T} --headless --no-music --size 640x360 --frames 1 --screenshot ${REL_OUT}/big.png)
bad_input(stats_too_large 1 "cannot write .*big.json: File too large"
  NO_FILE ${REL_OUT}/big.json ${REL_OUT}/big.json.tmp
  COMMAND ${LIMITED} 1 ${HEADLESS} --frames 1 --stats ${REL_OUT}/big.json)
bad_input(record_too_large 1 "cannot write .*frame_000000.png: File too large"
  NO_FILE ${REL_OUT}/big_frames
  COMMAND ${LIMITED} 4 ${T} --headless --no-music --size 640x360 --frames 3 --record ${REL_OUT}/big_frames)

# OpenGL too old: Mesa's MESA_GL_VERSION_OVERRIDE caps what the driver
# offers, so the 3.3 core context the demo asks for cannot be made.
bad_input(gl_too_old_headless 1 "OSMesa cannot create an OpenGL 3.3 core context"
  ENV MESA_GL_VERSION_OVERRIDE=3.2 COMMAND ${HEADLESS} --frames 1)
bad_input(gl_too_old_window 1 "cannot create an OpenGL 3.3 core window"
  ENV MESA_GL_VERSION_OVERRIDE=2.1 COMMAND ${XVFB_RUN} ${T} --no-music --size 64x36 --frames 1)
# No audio device: OpenAL Soft told to use a backend that does not exist
# (ALSOFT_DRIVERS), whatever sound hardware the machine has. The demo says so
# once and runs silent on its own clock (exit 0).
bad_input(no_audio_device 0 "no audio device: the music is silent"
  ENV ALSOFT_DRIVERS=no_such_backend COMMAND ${XVFB_RUN} ${T} --size 64x36 --frames 3)

# --- soak: a simulated hour headless (tribbles-soak, see soak.cpp) ----------
# Not in the everyday run: -DTRIBBLES_SOAK=ON registers soak.one_hour (label
# soak; scripts/test.sh runs it). soak.smoke, two simulated minutes of the
# same checks, keeps the program honest in every run.
add_executable(tribbles-soak soak.cpp)
target_link_libraries(tribbles-soak PRIVATE tribbles_app)
option(TRIBBLES_SOAK "Register the one-hour soak test (label soak)" OFF)
add_test(NAME soak.smoke COMMAND tribbles-soak --minutes 2 --render-every 30 --mode-seconds 10 --warmup 0.5
  --json ${REL_OUT}/soak_smoke.json)
set_tests_properties(soak.smoke PROPERTIES LABELS "reliability" TIMEOUT 600)
if(TRIBBLES_SOAK)
  add_test(NAME soak.one_hour COMMAND tribbles-soak --minutes 60 --render-every 120 --json ${REL_OUT}/soak.json)
  set_tests_properties(soak.one_hour PROPERTIES LABELS "soak;reliability" TIMEOUT 1800)
endif()

# --- GL hygiene: every camera mode at every quality, KHR_debug on ----------
# Reference frames cost ~6 s each at any size on llvmpipe: two of them.
foreach(quality low medium high reference)
  set(frames 6)
  if(quality STREQUAL "reference")
    set(frames 2)
  endif()
  foreach(camera free flight follow)
    add_test(NAME gl_clean.${quality}_${camera} COMMAND ${CMAKE_COMMAND}
      "-DCOMMAND=${TRIBBLES_EXE};--headless;--size;160x90;--frames;${frames};--quality;${quality};--camera;${camera}"
      -DSTATS=${REL_OUT}/gl_${quality}_${camera}.json -DCHECK=${PROJECT_SOURCE_DIR}/tests/golden/check_stats.cmake
      "-DENV=TRIBBLES_CACHE_DIR=${REL_OUT}/cache" -P ${CMAKE_CURRENT_SOURCE_DIR}/gl_clean.cmake)
    set_tests_properties(gl_clean.${quality}_${camera} PROPERTIES LABELS "reliability;gl" TIMEOUT 300)
  endforeach()
endforeach()
# The channel those runs rely on: a deliberate error reaches the KHR_debug
# callback and the error count on an OSMesa debug context.
add_executable(tribbles_gl_debug_test gl_debug_test.cpp)
target_link_libraries(tribbles_gl_debug_test PRIVATE tribbles_app GTest::gtest_main)
gtest_discover_tests(tribbles_gl_debug_test PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)
