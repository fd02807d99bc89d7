# Golden images: headless frames at fixed seeds and frames, compared with the
# PNGs in this folder. Tolerance: PSNR >= 40 dB and at most 0.1% of pixels
# with a channel off by more than 8/255 (llvmpipe's JIT may round a little
# differently on another CPU). On failure the actual image and a diff are
# written to <build>/tests/out/golden and their paths printed.
#
# Regenerate on purpose (and say why in the commit):
#   cmake --build build --target update-goldens
set(GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(GOLDEN_OUT ${TEST_OUT}/golden)
file(MAKE_DIRECTORY ${GOLDEN_OUT})
add_custom_target(update-goldens COMMENT "Rewriting tests/golden/*.png")
add_dependencies(update-goldens tribbles render_tests)
# The in-process renders (tests/render) rewrite theirs when given
# --update-goldens, which only this target passes.
add_custom_command(TARGET update-goldens POST_BUILD
  COMMAND $<TARGET_FILE:render_tests> --update-goldens VERBATIM)

function(golden_test name)
  # Arguments travel "|"-joined: a ;-list would be split by add_custom_command.
  list(JOIN ARGN "|" args)
  set(common -DTRIBBLES=${TRIBBLES_EXE} -DIMAGE_TOOL=$<TARGET_FILE:image_tool> -DNAME=${name}
             "-DARGS=${args}" -DGOLDEN_DIR=${GOLDEN_DIR} -DOUT_DIR=${GOLDEN_OUT})
  add_test(NAME golden.${name} COMMAND ${CMAKE_COMMAND} ${common} -P ${GOLDEN_DIR}/run_golden.cmake)
  set_tests_properties(golden.${name} PROPERTIES LABELS golden TIMEOUT 600)
  # The committed images come from single-precision Bullet; the double build's
  # tribbles move the same way but round differently, so by frame 90 a few
  # edges sit a pixel apart. Its determinism and stats tests still run.
  if(TRIBBLES_DOUBLE_PRECISION)
    set_tests_properties(golden.${name} PROPERTIES DISABLED ON)
  endif()
  add_custom_command(TARGET update-goldens POST_BUILD
    COMMAND ${CMAKE_COMMAND} ${common} -DUPDATE=ON -P ${GOLDEN_DIR}/run_golden.cmake VERBATIM)
endfunction()

golden_test(first_scene --size 320x180 --frames 30 --seed 1)
golden_test(first_scene_crowd --size 256x144 --frames 90 --seed 7 --tribbles 60)
# Every preset (first_scene is high), the follow camera and one full-size
# frame; the reference costs seconds a frame, so it takes 4 frames of 1/4 s.
golden_test(quality_low --size 320x180 --frames 30 --seed 1 --quality low)
golden_test(quality_medium --size 320x180 --frames 30 --seed 1 --quality medium)
golden_test(quality_reference --size 320x180 --frames 4 --fps 4 --seed 1 --quality reference)
golden_test(camera_follow --size 320x180 --frames 60 --seed 1 --camera follow)
golden_test(flight_1280x720 --size 1280x720 --frames 8 --fps 2 --seed 2 --camera flight)
# No two goldens show the same pixels (fur_beat0 once repeated fur_rest).
add_test(NAME golden.all_distinct COMMAND ${CMAKE_COMMAND} -DIMAGE_TOOL=$<TARGET_FILE:image_tool>
  -DGOLDEN_DIR=${GOLDEN_DIR} -P ${GOLDEN_DIR}/all_distinct.cmake)
set_tests_properties(golden.all_distinct PROPERTIES LABELS golden)
# The room under a pinned light (light.pin: the path is ignored): straight
# overhead, an evening sun, and grazing at 6 degrees.
golden_test(light_zenith --size 320x180 --frames 2 --set light.pin=1 --set light.azimuth=0 --set light.elevation=90)
golden_test(light_evening --size 320x180 --frames 2 --set light.pin=1 --set light.azimuth=300 --set light.elevation=25)
golden_test(light_grazing --size 320x180 --frames 2 --set light.pin=1 --set light.azimuth=125 --set light.elevation=6)

# The fur's contact sheet, its high row: the light table and the frame come
# from scripts/contact_sheet.sh, which makes the whole sheet.
set(sheet_script ${PROJECT_SOURCE_DIR}/scripts/contact_sheet.sh)
file(STRINGS ${sheet_script} sheet_lights REGEX "^[a-z0-9_]+ [0-9.]+ [0-9.]+$")
file(STRINGS ${sheet_script} sheet_frame REGEX "^FRAME=")
string(REGEX REPLACE "^FRAME=\"(.*)\"$" "\\1" sheet_frame "${sheet_frame}")
separate_arguments(sheet_frame)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sheet_script})
foreach(line ${sheet_lights})
  string(REPLACE " " ";" light "${line}")
  list(GET light 0 name)
  list(GET light 1 azimuth)
  list(GET light 2 elevation)
  golden_test(sheet_${name} ${sheet_frame} --quality high --set light.pin=1 --set light.azimuth=${azimuth}
    --set light.elevation=${elevation})
endforeach()

# Fur in the low sun (issue 19), the issue's frame (light pinned at 10
# degrees, the follow camera) at a quarter of the size: on the fur's pixels
# (fur_look: where the frame differs from the bare one), the luma contrast
# with today's fur shading is at least 1.37x that of the shading before
# (1.47 measured; 1.27 with fur.sky=0 alone, so the sky term's form is what
# carries it), and per-hair hue moves the fur's chromaticity (paired with
# fur.hair_hue=0: 5.7 thousandths measured, 0 without).
set(look_args --headless --no-music --size 320x180 --frames 20 --fps 20 --camera follow --set light.pin=1
  --set light.elevation=10)
set(look_renders)
foreach(run shaded old_shading bare hue_off)
  set(extra)
  if(run STREQUAL "old_shading")
    set(extra --set fur.sky=0 --set fur.hair_hue=0 --set fur.palettes=0 --set fur.self_shadow=0 --set fur.rim=0)
  elseif(run STREQUAL "bare")
    set(extra --set fur.enabled=0)
  elseif(run STREQUAL "hue_off")
    set(extra --set fur.hair_hue=0)
  endif()
  add_test(NAME golden.fur_look.render_${run} COMMAND ${TRIBBLES_EXE} ${look_args} ${extra}
    --screenshot ${GOLDEN_OUT}/fur_look_${run}.png)
  list(APPEND look_renders golden.fur_look.render_${run})
endforeach()
set(look ${GOLDEN_OUT}/fur_look)
add_test(NAME golden.fur_look_contrast_in_low_sun COMMAND fur_look contrast ${look}_shaded.png ${look}_bare.png
  ${look}_old_shading.png ${look}_bare.png 1.37)
add_test(NAME golden.fur_look_hair_hue COMMAND fur_look hue ${look}_shaded.png ${look}_hue_off.png ${look}_bare.png 2)
set_tests_properties(${look_renders} PROPERTIES FIXTURES_SETUP fur_look_frames LABELS golden)
set_tests_properties(golden.fur_look_contrast_in_low_sun golden.fur_look_hair_hue
  PROPERTIES FIXTURES_REQUIRED fur_look_frames LABELS golden)

# Shadows on make a visibly darker frame than shadows off (same frame
# otherwise): 0.017 of mean luminance since fur no longer shadows itself
# through the map (0.026 before); the margin is 0.01.
foreach(on 0 1)
  add_test(NAME golden.shadow_darker.render_${on} COMMAND ${TRIBBLES_EXE} --headless --no-music --size 320x180
    --frames 30 --set shadow.enabled=${on} --screenshot ${GOLDEN_OUT}/shadow_enabled_${on}.png)
  set_tests_properties(golden.shadow_darker.render_${on} PROPERTIES FIXTURES_SETUP shadow_frames LABELS golden)
endforeach()
add_test(NAME golden.shadow_darker COMMAND image_tool darker ${GOLDEN_OUT}/shadow_enabled_1.png
  ${GOLDEN_OUT}/shadow_enabled_0.png 0.01)
set_tests_properties(golden.shadow_darker PROPERTIES FIXTURES_REQUIRED shadow_frames LABELS golden)

# shadow.enabled=0 renders no map; a pinned light over still casters renders
# it once and keeps it (shadow.cache); the stats carry the shadow section.
add_test(NAME golden.shadow_off_stats COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=--size;160x90;--frames;10;--set;shadow.enabled=0" -DOUT=${GOLDEN_OUT}/shadow_off.json
  "-DEXPECT=shadow.enabled=OFF;shadow.renders=^0$;shadow.frames=^0$;gl_errors=^0$"
  -P ${GOLDEN_DIR}/check_stats.cmake)
add_test(NAME golden.shadow_cache_stats COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=--size;160x90;--frames;10;--tribbles;0;--set;physics.scripted=0;--set;light.pin=1;--set;shadow.cache=1"
  -DOUT=${GOLDEN_OUT}/shadow_cache.json "-DEXPECT=shadow.renders=^1$;shadow.cached=^9$;light.pinned=ON"
  -P ${GOLDEN_DIR}/check_stats.cmake)
add_test(NAME golden.shadow_moving_stats COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=--size;160x90;--frames;10" -DOUT=${GOLDEN_OUT}/shadow_moving.json
  "-DEXPECT=shadow.renders=^10$;shadow.casters_drawn>0;shadow.texel_mm>0;light.direction.1>0"
  -P ${GOLDEN_DIR}/check_stats.cmake)
set_tests_properties(golden.shadow_off_stats golden.shadow_cache_stats golden.shadow_moving_stats
  PROPERTIES LABELS golden)

# A headless frame is not blank, has the asked size, and two identical runs
# give identical pixels.
add_test(NAME golden.not_blank.render COMMAND ${TRIBBLES_EXE} --headless --no-music --size 320x180 --frames 30
  --screenshot ${GOLDEN_OUT}/repeat_a.png)
add_test(NAME golden.not_blank COMMAND image_tool not-blank ${GOLDEN_OUT}/repeat_a.png 320x180)
add_test(NAME golden.repeat.render COMMAND ${TRIBBLES_EXE} --headless --no-music --size 320x180 --frames 30
  --screenshot ${GOLDEN_OUT}/repeat_b.png)
add_test(NAME golden.repeat_is_identical COMMAND image_tool identical ${GOLDEN_OUT}/repeat_a.png
  ${GOLDEN_OUT}/repeat_b.png)
set_tests_properties(golden.not_blank.render golden.repeat.render PROPERTIES FIXTURES_SETUP repeat_frames)
set_tests_properties(golden.not_blank golden.repeat_is_identical PROPERTIES FIXTURES_REQUIRED repeat_frames)
set_tests_properties(golden.not_blank.render golden.repeat.render golden.not_blank golden.repeat_is_identical
  PROPERTIES LABELS golden)

# Zero GL errors in a headless run, stats naming the software renderer, and
# every --stats key docs/design.md lists.
add_test(NAME golden.stats_and_gl_errors COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=--size;160x90;--frames;20;--seed;3" -DOUT=${GOLDEN_OUT}/stats.json
  "-DEXPECT=gl_errors=^0$;renderer=llvmpipe;frames=^20$;size.0=^160$;size.1=^90$;seed=^3$;quality=^high$;frame_ms.median>0;frame_ms.p95>0;frame_ms.max>0;cpu_ms.median>0;cpu_ms.main_thread_median>0;render.draw_calls>0;render.fragments>1000"
  -P ${GOLDEN_DIR}/check_stats.cmake)
set_tests_properties(golden.stats_and_gl_errors PROPERTIES LABELS golden)

# --- camera modes headless ---------------------------------------------------
# The flight is the benchmark's fixed path: a golden frame, and two runs give
# the same pixels frame by frame (follow too: it rides the simulation).
golden_test(camera_flight --size 320x180 --frames 150 --seed 1 --camera flight)
function(repeat_test name)
  list(JOIN ARGN "|" args)
  add_test(NAME golden.${name} COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
    -DIMAGE_TOOL=$<TARGET_FILE:image_tool> "-DARGS=${args}" -DOUT_DIR=${GOLDEN_OUT}/${name}
    -P ${GOLDEN_DIR}/repeat_frames.cmake)
  set_tests_properties(golden.${name} PROPERTIES LABELS golden TIMEOUT 600)
endfunction()
repeat_test(flight_repeats_every_frame --camera flight --size 160x90 --fps 10 --frames 40)
repeat_test(follow_repeats_every_frame --camera follow --size 160x90 --fps 10 --frames 40)
# --headless --quality auto follows a deterministic rule (a frame costs its
# fragments at auto.headless_fill; the virtual clock times the holds): at a
# target no frame here holds it steps down to low at a reduced scale, and two
# runs agree frame by frame, scaled frames included. The renderer then draws
# with the level's shadow knobs (low's size; below half scale a small map).
set(AUTO_ARGS --quality auto --set auto.fps=240 --size 160x90 --fps 10 --frames 60)
repeat_test(auto_repeats_every_frame ${AUTO_ARGS})
list(JOIN AUTO_ARGS ";" auto_args)
add_test(NAME golden.auto_headless_stats COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=${auto_args}" -DOUT=${GOLDEN_OUT}/auto.json
  "-DEXPECT=quality=^auto$;auto.cost=^fragments$;auto.downs>0;auto.scale<1;auto.preset=^low$;shadow.size=^512$;shadow.map_size<200;gl_errors=^0$"
  -P ${GOLDEN_DIR}/check_stats.cmake)
set_tests_properties(golden.auto_headless_stats PROPERTIES LABELS golden)
# Low draws its scene at render.scale 0.6 in a 720p view (auto off: the
# stats' auto.scale is the scale drawn), and at full size where that would
# be under render.scale_min_height (quality_low's 320x180 frame above).
add_test(NAME golden.low_scene_scale COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=--quality;low;--size;1280x720;--frames;2" -DOUT=${GOLDEN_OUT}/low_720.json
  "-DEXPECT=auto.enabled=^(false|OFF)$;auto.scale>0.59;auto.scale<0.61;auto.preset=^low$;gl_errors=^0$"
  -P ${GOLDEN_DIR}/check_stats.cmake)
add_test(NAME golden.low_small_scene_full_size COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=--quality;low;--size;320x180;--frames;2" -DOUT=${GOLDEN_OUT}/low_180.json
  "-DEXPECT=auto.scale>0.99;auto.preset=^low$;gl_errors=^0$"
  -P ${GOLDEN_DIR}/check_stats.cmake)
set_tests_properties(golden.low_scene_scale golden.low_small_scene_full_size PROPERTIES LABELS golden)

# Follow with many, one and no tribbles: runs clean, the eye ends in the room.
foreach(count 24 1 0)
  add_test(NAME golden.follow_${count}_tribbles COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
    "-DARGS=--camera;follow;--tribbles;${count};--size;96x54;--frames;90" -DOUT=${GOLDEN_OUT}/follow_${count}.json
    "-DEXPECT=gl_errors=^0$;camera.modes_visited.0=^follow$;camera.position.0>-5.75;camera.position.0<5.75;camera.position.1>0.25;camera.position.1<7.75;camera.position.2>-5.75;camera.position.2<5.75"
    -P ${GOLDEN_DIR}/check_stats.cmake)
  set_tests_properties(golden.follow_${count}_tribbles PROPERTIES LABELS golden)
endforeach()

# The overlay is off headless unless overlay.headless=1 (its frame time would
# make pixels differ between runs); asked for, it draws without GL errors.
add_test(NAME golden.overlay_headless.render COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=--size;320x180;--frames;30;--set;overlay.headless=1;--screenshot;${GOLDEN_OUT}/overlay_on.png"
  -DOUT=${GOLDEN_OUT}/overlay.json "-DEXPECT=gl_errors=^0$;render.draw_calls>2" -P ${GOLDEN_DIR}/check_stats.cmake)
add_test(NAME golden.overlay_headless_draws
  COMMAND image_tool differ ${GOLDEN_OUT}/repeat_a.png ${GOLDEN_OUT}/overlay_on.png)
set_tests_properties(golden.overlay_headless.render PROPERTIES FIXTURES_SETUP overlay_frame LABELS golden)
set_tests_properties(golden.overlay_headless_draws PROPERTIES FIXTURES_REQUIRED "overlay_frame;repeat_frames"
  LABELS golden)

# Fur level of detail: on the flight path, LOD draws fewer shells per frame
# than the same fixed ceiling without it.
add_test(NAME golden.fur_lod_draws_fewer_shells COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DFIRST=--camera|flight|--size|320x180|--frames|40|--fps|8|--set|fur.lod=1"
  "-DSECOND=--camera|flight|--size|320x180|--frames|40|--fps|8|--set|fur.lod=0"
  -DKEY=render.shells_drawn -DOUT=${GOLDEN_OUT}/fur_lod -P ${GOLDEN_DIR}/compare_stats.cmake)
set_tests_properties(golden.fur_lod_draws_fewer_shells PROPERTIES LABELS golden)

# Music moves the fur: ten seconds into the default track (virtual clock at
# 10 fps, a beat of 0.2), a close follow view differs from the same run
# without music, and two runs with music give identical pixels. The music
# also makes tribbles jump harder, which alone would change the frame, so
# every run has physics.beat_boost=0, and with the fur off the music changes
# no pixel at all: what differs is the fur. With it on, at least 1% of the
# pixels change by more than 2/255 (1.96% measured; 0 without the tremble).
set(music_args --headless --camera follow --size 256x144 --fps 10 --frames 100 --set physics.beat_boost=0)
set(music_renders)
foreach(run a b silent bare bare_silent)
  set(extra)
  if(run MATCHES "silent")
    list(APPEND extra --no-music)
  endif()
  if(run MATCHES "bare")
    list(APPEND extra --set fur.enabled=0)
  endif()
  add_test(NAME golden.music_fur.render_${run} COMMAND ${TRIBBLES_EXE} ${music_args} ${extra}
    --screenshot ${GOLDEN_OUT}/music_${run}.png)
  list(APPEND music_renders golden.music_fur.render_${run})
endforeach()
add_test(NAME golden.music_fur_is_reproducible COMMAND image_tool identical ${GOLDEN_OUT}/music_a.png ${GOLDEN_OUT}/music_b.png)
add_test(NAME golden.music_moves_the_fur COMMAND image_tool differ ${GOLDEN_OUT}/music_a.png
  ${GOLDEN_OUT}/music_silent.png 0.01 2)
add_test(NAME golden.music_moves_only_the_fur COMMAND image_tool identical ${GOLDEN_OUT}/music_bare.png
  ${GOLDEN_OUT}/music_bare_silent.png)
set(music_checks golden.music_fur_is_reproducible golden.music_moves_the_fur golden.music_moves_only_the_fur)
set_tests_properties(${music_renders} PROPERTIES FIXTURES_SETUP music_frames ENVIRONMENT TRIBBLES_CACHE_DIR=${TEST_OUT}/cache)
set_tests_properties(${music_checks} PROPERTIES FIXTURES_REQUIRED music_frames)
set_tests_properties(${music_renders} ${music_checks} PROPERTIES LABELS "golden;music")

# Physics through the demo's command line (issue 3, "What it must show"):
# 200 tribbles for two simulated minutes and 1000 for ten seconds, headless,
# report no NaN, nothing escaped and penetration under 3 cm. The physics sees
# only whole steps, so 720 frames of 1/6 s (20 steps each) are exactly the
# physics of `--frames 7200` at 60 fps (14400 steps), at a tenth of the
# rendering; -DTRIBBLES_SLOW_TESTS=ON adds the literal commands (minutes each).
option(TRIBBLES_SLOW_TESTS "Also run the literal long CLI physics commands" OFF)
function(physics_cli_test name tribbles frames steps)
  add_test(NAME golden.physics_${name} COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
    "-DARGS=--size;16x16;--tribbles;${tribbles};--frames;${frames};${ARGN}" -DOUT=${GOLDEN_OUT}/physics_${name}.json
    "-DEXPECT=physics.nan_count=^0$;physics.escaped=^0$;physics.max_penetration<0.03;physics.steps=^${steps}$;physics.tribbles=^${tribbles}$;physics.max_steps_per_frame<31"
    -P ${GOLDEN_DIR}/check_stats.cmake)
  set_tests_properties(golden.physics_${name} PROPERTIES LABELS "golden;physics" TIMEOUT 1500)
endfunction()
# Shadows and fur off in the fast variants: they never touch the physics, and
# at 16x16 a 2048² shadow map and the fur of 200 tribbles were most of the
# run's time (213 s of CI's everyday part).
set(PHYSICS_ONLY --fps 6 --set physics.max_steps=30 --set shadow.enabled=0 --set fur.enabled=0)
physics_cli_test(200_tribbles 200 720 14400 ${PHYSICS_ONLY})
physics_cli_test(1000_tribbles 1000 60 1200 ${PHYSICS_ONLY})
if(TRIBBLES_SLOW_TESTS)
  physics_cli_test(200_tribbles_7200_frames 200 7200 14400)
  physics_cli_test(1000_tribbles_600_frames 1000 600 1200)
endif()
