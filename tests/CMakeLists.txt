# The test suite (ctest): unit tests of pure logic (GoogleTest), command-line
# behaviour (exit status and message of every bad input), golden images from
# headless runs, and the windowed demo under Xvfb when Xvfb is installed.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(tribbles_unit_tests
  unit/options_test.cpp
  unit/settings_test.cpp
  unit/fixed_step_clock_test.cpp
  unit/image_compare_test.cpp
  unit/json_writer_test.cpp
  unit/free_fly_camera_test.cpp
  unit/mesh_data_test.cpp
  unit/shader_log_test.cpp
  unit/closed_bspline_test.cpp
  unit/light_path_test.cpp
  unit/light_basis_test.cpp
  unit/shadow_frustum_test.cpp
  unit/sine_relief_test.cpp)
target_link_libraries(tribbles_unit_tests PRIVATE tribbles_app tribbles_light tribbles_material GTest::gtest_main)
gtest_discover_tests(tribbles_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(image_tool tools/image_tool.cpp)
target_link_libraries(image_tool PRIVATE tribbles_core)

set(TRIBBLES_EXE $<TARGET_FILE:tribbles>)
set(TEST_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${TEST_OUT})

# --- command line: exit status 2 and one clear line for every bad value ------
function(cli_test name exit_code stderr_regex)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${TRIBBLES_EXE};${ARGN}" -DEXIT=${exit_code}
            "-DSTDERR=${stderr_regex}" -DONE_LINE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

cli_test(unknown_flag 2 "unknown option '--no-such-flag'" --no-such-flag)
cli_test(size_zero 2 "--size: '0x0'" --size 0x0)
cli_test(size_negative 2 "--size: '-5x3'" --size -5x3)
cli_test(size_huge 2 "--size: '99999x99999'" --size 99999x99999)
cli_test(frames_word 2 "--frames: 'abc'" --frames abc)
cli_test(frames_negative 2 "--frames: '-1'" --frames -1)
cli_test(fps_zero 2 "--fps: '0'" --fps 0)
cli_test(fps_nan 2 "--fps: 'nan'" --fps nan)
cli_test(fps_inf 2 "--fps: 'inf'" --fps inf)
cli_test(seed_too_large 2 "--seed: '18446744073709551616'" --seed 18446744073709551616)
cli_test(set_unknown 2 "unknown setting 'no.such'" --set no.such=1)
cli_test(set_negative 2 "out of range" --set fur.shells=-1)
cli_test(set_absurd 2 "out of range" --set shadow.size=1000000)
cli_test(set_not_a_number 2 "is not an integer" --set fur.shells=many)
cli_test(set_no_value 2 "expects NAME=VALUE" --set fur.shells)
cli_test(camera_unknown 2 "free, flight or follow" --camera orbit)
cli_test(quality_unknown 2 "low, medium, high or reference" --quality ultra)
cli_test(missing_value 2 "--size needs a value" --size)
cli_test(stats_unwritable 1 "cannot write /nonexistent/s.json" --headless --frames 1 --stats /nonexistent/s.json)
cli_test(screenshot_unwritable 1 "cannot write /nonexistent/a.png" --headless --frames 1 --screenshot /nonexistent/a.png)
cli_test(screenshot_is_directory 1 "is a directory" --headless --frames 1 --screenshot ${TEST_OUT})

add_test(NAME cli.help COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${TRIBBLES_EXE};--help" -DEXIT=0
  "-DSTDOUT=--headless.*--frames.*--fps.*--size.*--seed.*--tribbles.*--quality.*--set.*--list-settings.*--music.*--no-music.*--camera.*--fullscreen.*--screenshot.*--record.*--stats.*--beats.*--bench"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
add_test(NAME cli.list_settings COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${TRIBBLES_EXE};--list-settings" -DEXIT=0
  "-DSTDOUT=fur.shells = 32.*fur.lod.*shadow.enabled.*shadow.size.*shadow.pcf.*cull.enabled.*physics.hz"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
add_test(NAME cli.version COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${TRIBBLES_EXE};--version" -DEXIT=0
  "-DSTDOUT=^tribbles ${PROJECT_VERSION}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
add_test(NAME cli.no_display COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${TRIBBLES_EXE};--frames;1" -DEXIT=1
  "-DSTDERR=cannot open a window.*--headless" -DONE_LINE=ON -DUNSET_DISPLAY=ON
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
add_test(NAME cli.missing_shader_dir COMMAND ${CMAKE_COMMAND}
  "-DCOMMAND=${TRIBBLES_EXE};--headless;--frames;1" -DEXIT=1 "-DSTDERR=has no shaders/ directory" -DONE_LINE=ON
  "-DENV=TRIBBLES_DATA_DIR=${TEST_OUT}/nowhere" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
# A shader with a mistake on line 3 of room.frag: the message names file and line.
set(BROKEN_DATA ${TEST_OUT}/broken_data)
add_test(NAME cli.shader_error.setup COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/shaders
  -DDST=${BROKEN_DATA}/shaders -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/break_shader.cmake)
add_test(NAME cli.shader_error COMMAND ${CMAKE_COMMAND}
  "-DCOMMAND=${TRIBBLES_EXE};--headless;--frames;1" -DEXIT=1 "-DSTDERR=shaders/room.frag:3: .*error"
  -DONE_LINE=ON "-DENV=TRIBBLES_DATA_DIR=${BROKEN_DATA}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
set_tests_properties(cli.shader_error.setup PROPERTIES FIXTURES_SETUP broken_shader)
set_tests_properties(cli.shader_error PROPERTIES FIXTURES_REQUIRED broken_shader)
set_tests_properties(cli.help cli.list_settings cli.version cli.no_display cli.missing_shader_dir
  cli.shader_error.setup cli.shader_error PROPERTIES LABELS cli)

# No GL function may bind at link time (gfx/gl.h explains why).
add_test(NAME cli.no_link_time_gl_symbols
  COMMAND sh -c "! nm -D --undefined-only '${TRIBBLES_EXE}' | grep -E ' gl[A-Z]'")
set_tests_properties(cli.no_link_time_gl_symbols PROPERTIES LABELS cli)

# --- headless frames: golden images, determinism, stats ----------------------
add_subdirectory(golden)

# --- the window under Xvfb --------------------------------------------------
find_program(XVFB Xvfb)
find_program(XDOTOOL xdotool)
find_program(IMPORT import)
if(XVFB AND XDOTOOL AND IMPORT)
  add_test(NAME window.keys_mouse_escape
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/window_test.sh ${TRIBBLES_EXE} ${TEST_OUT}/window)
  set_tests_properties(window.keys_mouse_escape PROPERTIES LABELS window TIMEOUT 120 RUN_SERIAL ON)
else()
  message(STATUS "Xvfb, xdotool or ImageMagick missing: the window tests are skipped")
endif()

# --- shadows rendered in-process (OSMesa) against a CPU ray caster ----------
add_executable(tribbles_render_tests render/shadow_render_test.cpp)
target_link_libraries(tribbles_render_tests PRIVATE tribbles_app tribbles_light GTest::gtest_main)
gtest_discover_tests(tribbles_render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

# --- the shadow sweep for the benchmark (a program that reports; not a test) --
add_executable(tribbles_shadow_bench bench/shadow_bench.cpp)
target_link_libraries(tribbles_shadow_bench PRIVATE tribbles_app tribbles_light)
