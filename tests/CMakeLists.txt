# The test suite (ctest): unit tests of pure logic (GoogleTest), command-line
# behaviour (exit status and message of every bad input), golden images from
# headless runs, and the windowed demo under Xvfb when Xvfb is installed.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(tribbles_unit_tests
  unit/options_test.cpp
  unit/gpu_timing_test.cpp
  unit/settings_test.cpp
  unit/docs_test.cpp
  unit/fixed_step_clock_test.cpp
  unit/image_compare_test.cpp
  unit/json_writer_test.cpp
  unit/free_fly_camera_test.cpp
  unit/mesh_data_test.cpp
  unit/shader_log_test.cpp
  unit/closed_bspline_test.cpp
  unit/flight_path_test.cpp
  unit/follow_camera_test.cpp
  unit/camera_rig_test.cpp
  unit/overlay_layout_test.cpp
  unit/overlay_figures_test.cpp
  unit/fur_test.cpp
  unit/shell_mesh_lod_test.cpp
  unit/fur_screen_tiles_test.cpp
  unit/fur_coverage_tiles_test.cpp
  unit/fur_depth_reduce_test.cpp
  unit/coat_color_test.cpp
  unit/fin_test.cpp
  unit/ssim_test.cpp
  unit/plot_test.cpp
  unit/bench_rows_test.cpp
  unit/beat_analysis_test.cpp
  unit/region_error_test.cpp
  unit/beat_metrics_test.cpp
  unit/ogg_guard_test.cpp
  unit/vorbis_decode_test.cpp
  unit/music_test.cpp
  tools/ogg_craft.cpp
  unit/physics_parts_test.cpp
  unit/physics_world_test.cpp
  unit/light_path_test.cpp
  unit/light_basis_test.cpp
  unit/shadow_frustum_test.cpp
  unit/shadow_map_rules_test.cpp
  unit/sine_relief_test.cpp
  unit/tweak_panel_test.cpp
  unit/auto_quality_test.cpp
  unit/auto_host_test.cpp)
target_link_libraries(tribbles_unit_tests PRIVATE tribbles_app tribbles_light tribbles_material tribbles_bench tribbles_synth GTest::gtest_main PkgConfig::STB
  tribbles::imgui)
target_include_directories(tribbles_unit_tests PRIVATE tools)
target_compile_definitions(tribbles_unit_tests PRIVATE TRIBBLES_TEST_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  TRIBBLES_TEST_SOURCE="${PROJECT_SOURCE_DIR}"
  TRIBBLES_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out"
  TRIBBLES_TEST_DOUBLE=$<BOOL:${TRIBBLES_DOUBLE_PRECISION}>)
gtest_discover_tests(tribbles_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Playback through OpenAL Soft's wave backend: OpenAL reads ALSOFT_CONF.
set(PLAYBACK_WAV ${CMAKE_CURRENT_BINARY_DIR}/out/playback.wav)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/out/alsoft_wave.conf "[general]\ndrivers=wave\n[wave]\nfile=${PLAYBACK_WAV}\n")
add_executable(tribbles_playback_test audio/playback_test.cpp tools/ogg_craft.cpp)
target_link_libraries(tribbles_playback_test PRIVATE tribbles_audio GTest::gtest_main)
target_include_directories(tribbles_playback_test PRIVATE tools)
target_compile_definitions(tribbles_playback_test PRIVATE TRIBBLES_TEST_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  TRIBBLES_TEST_WAV="${PLAYBACK_WAV}")
add_test(NAME audio.playback_reaches_the_device COMMAND tribbles_playback_test)
set_tests_properties(audio.playback_reaches_the_device PROPERTIES LABELS audio TIMEOUT 60
  ENVIRONMENT "ALSOFT_CONF=${CMAKE_CURRENT_BINARY_DIR}/out/alsoft_wave.conf")

# Physics under stress: long simulated runs, one ctest each so -j spreads them.
add_executable(tribbles_physics_tests unit/physics_stress_test.cpp)
target_link_libraries(tribbles_physics_tests PRIVATE tribbles_physics PkgConfig::BULLET GTest::gtest_main)
gtest_discover_tests(tribbles_physics_tests PROPERTIES LABELS physics TIMEOUT 300 DISCOVERY_TIMEOUT 60)

add_executable(image_tool tools/image_tool.cpp)
target_link_libraries(image_tool PRIVATE tribbles_core)
# An image that cannot be read is an error (exit 3) for every check, never
# an answer: `differ` or `! identical` on a missing file must not pass.
add_test(NAME tools.image_tool_unreadable COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tools/image_tool_unreadable.sh
  $<TARGET_FILE:image_tool> ${PROJECT_SOURCE_DIR}/tests/golden/fur_rest.png ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(tools.image_tool_unreadable PROPERTIES LABELS unit)
# No function over 80 lines in src/ and tools/ (a braced initialiser's rows
# are data and do not count) but the Ogg header parser's two checks.
add_executable(function_length tools/function_length.cpp)
add_test(NAME source.function_length COMMAND function_length 80 ${PROJECT_SOURCE_DIR}
  --allow src/audio/ogg/ogg_guard.cpp:check_ogg_vorbis_stream
  --allow src/audio/ogg/vorbis_headers.cpp:check_setup_header src tools)
set_tests_properties(source.function_length PROPERTIES LABELS unit)
# How fur reads on the pixels it covers: luma contrast, hue spread (issue 19).
add_executable(fur_look tools/fur_look.cpp)
target_link_libraries(fur_look PRIVATE tribbles_core)

set(TRIBBLES_EXE $<TARGET_FILE:tribbles>)
set(TEST_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${TEST_OUT})

# A benchmark smoke test: `sh -c RUN` writes the JSON at OUT_JSON, which must
# then pass every check in the list CHECKS (bench/json_checks.cmake says what
# a check is). LABEL is the test's ctest label.
function(bench_json_test name label checks out_json run)
  string(REPLACE ";" "@" checks "${checks}")
  add_test(NAME ${name} COMMAND sh -c
    "${run} && '${CMAKE_COMMAND}' -DOUT='${out_json}' '-DCHECKS=${checks}' -P '${CMAKE_CURRENT_SOURCE_DIR}/bench/json_checks.cmake'")
  set_tests_properties(${name} PROPERTIES LABELS ${label})
endfunction()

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

add_subdirectory(reliability) # more bad input: outputs, old OpenGL, no audio device
add_subdirectory(egl)         # --headless=egl: same pixels as OSMesa, failures, the GPU check
if(TRIBBLES_VIDEO)
  add_subdirectory(record)    # --record FILE.mp4 / .mkv / .webm, read back with ffprobe
endif()

# --- music: --beats, bad music files, headless beat on the virtual clock ------
set(DEFAULT_TRACK ${PROJECT_SOURCE_DIR}/assets/music/tribble_groove.ogg)
set(BAD_MUSIC ${TEST_OUT}/bad_music)
# Rewrites tests/fuzz/corpus/fuzz_ogg from the default track (run by hand).
add_executable(make_ogg_corpus fuzz/make_ogg_corpus.cpp tools/ogg_craft.cpp)
target_link_libraries(make_ogg_corpus PRIVATE tribbles_audio)
target_include_directories(make_ogg_corpus PRIVATE tools)
add_executable(make_bad_music tools/make_bad_music.cpp tools/ogg_craft.cpp)
target_link_libraries(make_bad_music PRIVATE tribbles_audio)
target_include_directories(make_bad_music PRIVATE tools)
add_executable(beat_score tools/beat_score.cpp)
target_link_libraries(beat_score PRIVATE tribbles_audio)
add_test(NAME music.bad_files.setup COMMAND make_bad_music ${DEFAULT_TRACK} ${BAD_MUSIC})
set_tests_properties(music.bad_files.setup PROPERTIES FIXTURES_SETUP bad_music LABELS music)
add_test(NAME music.beats_of_the_default_track COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  -DSCORE=$<TARGET_FILE:beat_score> -DTRACK=${DEFAULT_TRACK}
  -DTRUTH=${PROJECT_SOURCE_DIR}/assets/music/tribble_groove.beats.txt -DOUT=${TEST_OUT}/default_track.beats.txt
  -DMIN_F=0.9 -P ${CMAKE_CURRENT_SOURCE_DIR}/audio/beats_match.cmake)
# Every bad file: --beats exits 1 with one line; the demo says one line and goes on (exit 0).
set(cache_env "ENV=TRIBBLES_CACHE_DIR=${TEST_OUT}/cache")
foreach(bad missing a_directory empty random truncated corrupted absurd_header crafted_comment)
  add_test(NAME music.beats_refuses_${bad} COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${TRIBBLES_EXE};--beats;${BAD_MUSIC}/${bad}.ogg" -DEXIT=1 "-DSTDERR=^tribbles: .*${bad}" -DONE_LINE=ON
    "-D${cache_env}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
  add_test(NAME music.demo_survives_${bad} COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${TRIBBLES_EXE};--headless;--frames;3;--size;64x36;--music;${BAD_MUSIC}/${bad}.ogg" -DEXIT=0
    "-DSTDERR=music: .*${bad}.*without music" -DONE_LINE=ON "-D${cache_env}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
  set_tests_properties(music.beats_refuses_${bad} music.demo_survives_${bad} PROPERTIES FIXTURES_REQUIRED bad_music)
endforeach()
add_test(NAME music.headless_beat_is_reproducible COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  -DOUT=${TEST_OUT}/music_stats -P ${CMAKE_CURRENT_SOURCE_DIR}/audio/music_stats.cmake)
file(MAKE_DIRECTORY ${TEST_OUT}/music_stats)
get_property(music_tests DIRECTORY PROPERTY TESTS)
list(FILTER music_tests INCLUDE REGEX "^music\\.")
set_tests_properties(${music_tests} PROPERTIES LABELS music)

# The real-music corpus (tests/audio/music_corpus.txt: tracker modules of
# Debian packages, scripts/install-deps.sh --test) rendered with their true
# beats, then scored: the floors hold what the tracker reaches (README, Music);
# some tracks are checked on their own: ironseed-aard (0) is the one the
# quarter-beat check (beat_tracker.cpp, quarter_phase) brought onto the rows,
# freedroid-dreamfish-green_beret (18) the one the stiffer final path holds
# there (splice_paths), ironseed-combat (3) and pekka-kana-2-intro (7) the
# corpus's own conventions (tools/music_corpus: the 200 BPM rule per section,
# no beats in silence).
# Label realmusic, not music: the sanitizer build (label music) does not
# build the corpus tools, and the analysis code is under it through --beats.
if(TARGET tribbles-music-corpus AND TARGET tribbles-music-bench)
  set(REAL_CORPUS ${TEST_OUT}/real_corpus)
  add_test(NAME realmusic.corpus.setup COMMAND tribbles-music-corpus
    ${CMAKE_CURRENT_SOURCE_DIR}/audio/music_corpus.txt ${REAL_CORPUS})
  set_tests_properties(realmusic.corpus.setup PROPERTIES FIXTURES_SETUP real_corpus TIMEOUT 600 LABELS realmusic)
  add_test(NAME realmusic.corpus_beats COMMAND sh -c
    "'$<TARGET_FILE:tribbles-music-bench>' --corpus '${REAL_CORPUS}' --corpus-only --no-aubio --out '${REAL_CORPUS}/bench' && '${CMAKE_COMMAND}' -DOUT='${REAL_CORPUS}/bench/music_bench.json' '-DEXPECT=music.corpus.tracks_count>29;music.corpus.packages>4;music.corpus.ours.mean_f>0.888;music.corpus.ours.mean_f_allowed>0.947;music.corpus.ours.mean_amlt>0.950;music.corpus.tracks.11.name=gl-117-dark;music.corpus.tracks.11.ours.f>0.95;music.corpus.tracks.0.name=ironseed-aard;music.corpus.tracks.0.ours.f>0.9;music.corpus.tracks.3.name=ironseed-combat;music.corpus.tracks.3.ours.f>0.95;music.corpus.tracks.7.name=pekka-kana-2-intro;music.corpus.tracks.7.ours.f>0.95;music.corpus.tracks.18.name=freedroid-dreamfish-green_beret;music.corpus.tracks.18.ours.f>0.95;music.corpus.ours.tempo_acc1>0.9;music.corpus.ours.tempo_acc2>0.97' -P '${CMAKE_CURRENT_SOURCE_DIR}/golden/check_stats.cmake'")
  set_tests_properties(realmusic.corpus_beats PROPERTIES FIXTURES_REQUIRED real_corpus TIMEOUT 600 LABELS realmusic)
endif()

# --- headless frames: golden images, determinism, stats ----------------------
add_subdirectory(golden)

# In-process renders of hand-made frames (close-ups, pinned light), compared
# with goldens in tests/golden/ like the CLI ones.
add_executable(render_tests render/render_harness.cpp render/fur_render_test.cpp render/fur_shader_test.cpp render/fur_mesh_lod_test.cpp
  render/fur_shell_count_test.cpp render/fur_fin_test.cpp render/fur_target_test.cpp
  render/fur_self_shadow_test.cpp render/fur_vertex_light_test.cpp render/fur_maths_test.cpp
  render/fur_shadow_caster_test.cpp render/bench_fill_rate_test.cpp
  render/transform_feedback.cpp render/core_mesh_lod_test.cpp render/fur_march_test.cpp render/room_shadow_reach_test.cpp
  render/floor_shadow_tiles_test.cpp
  render/core_coat_test.cpp
  render/floor_footprints_test.cpp render/room_black_pixel_test.cpp render/render_tests_main.cpp)
target_link_libraries(render_tests PRIVATE tribbles_app tribbles_bench GTest::gtest)
target_compile_definitions(render_tests PRIVATE TRIBBLES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_tests PROPERTIES LABELS render WORKING_DIRECTORY ${TEST_OUT}/golden DISCOVERY_TIMEOUT 60)

# A missing or broken Dear ImGui stops the configure with a message naming the package.
add_test(NAME cmake.imgui_package_message
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${TEST_OUT}/imgui_package
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/imgui_package_test.cmake)
set_tests_properties(cmake.imgui_package_message PROPERTIES LABELS "cmake;panel" TIMEOUT 120)

# --- the window under Xvfb --------------------------------------------------
find_program(XVFB Xvfb)
find_program(XDOTOOL xdotool)
find_program(IMPORT import)
if(XVFB AND XDOTOOL AND IMPORT)
  add_test(NAME window.keys_mouse_escape
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/window_test.sh ${TRIBBLES_EXE} ${TEST_OUT}/window)
  # Exit 77: a tool went missing after configuring; reported as skipped.
  set_tests_properties(window.keys_mouse_escape PROPERTIES LABELS window TIMEOUT 180 RUN_SERIAL ON
    SKIP_RETURN_CODE 77)
  add_executable(wav_level tools/wav_level.cpp)
  add_test(NAME window.music_plays
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/window_music_test.sh ${TRIBBLES_EXE} $<TARGET_FILE:wav_level>
            ${TEST_OUT}/window_music)
  set_tests_properties(window.music_plays PROPERTIES LABELS "window;music" TIMEOUT 120 RUN_SERIAL ON
    SKIP_RETURN_CODE 77)
  add_test(NAME window.tweak_panel
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/panel_test.sh ${TRIBBLES_EXE} ${TEST_OUT}/window_panel)
  set_tests_properties(window.tweak_panel PROPERTIES LABELS "window;panel" TIMEOUT 180 RUN_SERIAL ON
    SKIP_RETURN_CODE 77)
  add_test(NAME window.auto_quality
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/auto_test.sh ${TRIBBLES_EXE} ${TEST_OUT}/window_auto)
  set_tests_properties(window.auto_quality PROPERTIES LABELS "window;auto" TIMEOUT 300 RUN_SERIAL ON
    SKIP_RETURN_CODE 77)
else()
  message(STATUS "Xvfb, xdotool or ImageMagick missing: the window tests are skipped")
endif()
if(XVFB AND XDOTOOL)
  add_test(NAME window.stop_continue_term
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/stall_test.sh ${TRIBBLES_EXE} ${TEST_OUT}/window_stall)
  set_tests_properties(window.stop_continue_term PROPERTIES LABELS "window;physics" TIMEOUT 120 RUN_SERIAL ON
    SKIP_RETURN_CODE 77)
endif()

# The physics benchmark runs and writes the JSON the bench reads. Asserted
# are properties of its numbers, not constants it writes: a finer time step
# rests deeper in nothing (rest penetration falls 60 > 120 > 240 > 1000 Hz)
# and conserves energy better against the 1000 Hz reference (whose error
# against itself is exactly 0), and the projection pass keeps penetration
# below the run without it at the same rate.
set(PHYSICS_CHECKS
  "physics.precision=^(float|double)$;physics.time_step.0.nan_count=0;physics.time_step.0.escaped=0"
  "physics.time_step.1.rest_penetration_mm<physics.time_step.0.rest_penetration_mm"
  "physics.time_step.2.rest_penetration_mm<physics.time_step.1.rest_penetration_mm"
  "physics.time_step.4.rest_penetration_mm<physics.time_step.2.rest_penetration_mm"
  "physics.time_step.1.energy_error<physics.time_step.0.energy_error"
  "physics.time_step.2.energy_error<physics.time_step.1.energy_error"
  "physics.time_step.4.hz=physics.reference_hz;physics.time_step.4.energy_error=0"
  "physics.time_step.1.hz=physics.time_step.3.hz"
  "physics.time_step.1.max_penetration_mm<physics.time_step.3.max_penetration_mm"
  "physics.step_cost.1.tribbles>physics.step_cost.0.tribbles")
bench_json_test(physics.bench_smoke physics "${PHYSICS_CHECKS}" "${TEST_OUT}/physics_bench.json"
  "'$<TARGET_FILE:tribbles-physics-bench>' --quick --out '${TEST_OUT}' >/dev/null")

# --- fuzzing: a bounded libFuzzer run of every target (skipped without clang)
set(TRIBBLES_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs in the test suite")
add_test(NAME fuzz.bounded_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzers.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz
          ${TRIBBLES_FUZZ_SECONDS})
set_tests_properties(fuzz.bounded_run PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 1800 RUN_SERIAL ON)

# No operator new per frame after warm-up (its own executable: it replaces
# the global operator new).
add_executable(hot_path_allocation_test render/hot_path_allocation_test.cpp)
target_link_libraries(hot_path_allocation_test PRIVATE tribbles_app GTest::gtest_main)
target_compile_definitions(hot_path_allocation_test PRIVATE TRIBBLES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hot_path_allocation_test PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

# --- shadows rendered in-process (OSMesa) against a CPU ray caster ----------
add_executable(tribbles_render_tests render/shadow_render_test.cpp)
target_link_libraries(tribbles_render_tests PRIVATE tribbles_app tribbles_light GTest::gtest_main)
gtest_discover_tests(tribbles_render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

# --- tribbles --bench: a tiny run writes bench.json and bench.png ------------
# Two frames at 96x54, physics and music benchmarks off. Asserted are
# properties the benchmark cannot write as constants: the reference row is
# computed against itself and exact, the masks see tribbles and shadow, the
# fur-region error falls as shells grow from 4 to 16 (not to 128: against the
# float reference, 128 shells in 8 bits lose light to rounding, docs/bench.md),
# no fur and no shadows score worse
# than high on their regions (and no fur worse on the fur than on the whole
# frame), butteraugli sees the missing fur, the naive row draws once per
# shell. Numbers of time are reported, never asserted.
set(BENCH_CHECKS
  "rows.0.name=^reference$;render.frames=^2$;render.width=^96$;rows[high].ms_median>0;rows[high].fragments>0"
  "rows[reference].ssim_min=1;rows[reference].fur_ssim_min=1;rows[reference].psnr_min=99;rows[reference].fur_psnr_min=99"
  "rows[reference].fur_pixels>50;rows[reference].shadow_pixels>50"
  "rows[shells 4].fur_ssim_mean<rows[shells 8].fur_ssim_mean;rows[shells 8].fur_ssim_mean<rows[shells 16].fur_ssim_mean"
  "rows[high, no fur].fur_ssim_mean<rows[high].fur_ssim_mean;rows[high, no fur].fur_ssim_mean<rows[high, no fur].ssim_mean"
  "rows[high, no shadows].shadow_ssim_mean<rows[high].shadow_ssim_mean;rows[high].fur_ssim_mean<1"
  "rows[high].butteraugli_mean<rows[high, no fur].butteraugli_mean;rows[naive].draw_calls>rows[naive].shells"
  "render.fill_rate.fragments_per_second>0;render.fill_rate.passed_fraction>0.999;render.fill_rate.round_cpu_ms.0>0;rows[high].fill_floor_ms>0;rows[high].x_fill_floor>0;rows[low].passes_ms.fur>0")
bench_json_test(bench.smoke bench "${BENCH_CHECKS}" "${TEST_OUT}/bench/bench.json"
  "rm -rf '${TEST_OUT}/bench' && '${TRIBBLES_EXE}' --bench --out '${TEST_OUT}/bench' --size 96x54 --frames 2 --set bench.physics=0 --set bench.music=0 >/dev/null && test -s '${TEST_OUT}/bench/bench.png'")
# Scoring a stride of the frames (bench.scored_frames): of 3 frames 2 are
# scored (0 and 2); the reference and the rows that cost like it draw on those
# only, every other row on all 3.
set(SCORED_CHECKS
  "render.frames=^3$;render.scored_frames=^2$;rows[high].ms_frames=^[^,]+,[^,]+,[^,]+$"
  "rows[reference].ms_frames=^[^,]+,[^,]+$;rows[self-shadow 32 steps].ms_frames=^[^,]+,[^,]+$"
  "rows[high].fur_ssim_frames=^[^,]+,[^,]+$;rows[reference].fur_ssim_min=1")
bench_json_test(bench.scored_frames bench "${SCORED_CHECKS}" "${TEST_OUT}/bench_scored/bench.json"
  "rm -rf '${TEST_OUT}/bench_scored' && '${TRIBBLES_EXE}' --bench --out '${TEST_OUT}/bench_scored' --size 96x54 --frames 3 --set bench.scored_frames=2 --set bench.physics=0 --set bench.music=0 >/dev/null")
cli_test(bench_out_unwritable 1 "cannot create the --out directory /proc/tribbles" --bench --out /proc/tribbles/bench)

# --- the shadow sweep for the benchmark (a program that reports; not a test) --
add_executable(tribbles_shadow_bench bench/shadow_bench.cpp)
target_link_libraries(tribbles_shadow_bench PRIVATE tribbles_app tribbles_light tribbles_physics)
