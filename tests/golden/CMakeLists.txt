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
add_dependencies(update-goldens tribbles)

function(golden_test name)
  # Arguments travel "|"-joined: a ;-list would be split by add_custom_command.
  list(JOIN ARGN "|" args)
  set(common -DTRIBBLES=${TRIBBLES_EXE} -DIMAGE_TOOL=$<TARGET_FILE:image_tool> -DNAME=${name}
             "-DARGS=${args}" -DGOLDEN_DIR=${GOLDEN_DIR} -DOUT_DIR=${GOLDEN_OUT})
  add_test(NAME golden.${name} COMMAND ${CMAKE_COMMAND} ${common} -P ${GOLDEN_DIR}/run_golden.cmake)
  set_tests_properties(golden.${name} PROPERTIES LABELS golden TIMEOUT 600)
  add_custom_command(TARGET update-goldens POST_BUILD
    COMMAND ${CMAKE_COMMAND} ${common} -DUPDATE=ON -P ${GOLDEN_DIR}/run_golden.cmake VERBATIM)
endfunction()

golden_test(first_scene --size 320x180 --frames 30 --seed 1)
golden_test(first_scene_crowd --size 256x144 --frames 90 --seed 7 --tribbles 60)
# The room under a pinned light (light.pin: the path is ignored): straight
# overhead, an evening sun, and grazing at 6 degrees.
golden_test(light_zenith --size 320x180 --frames 2 --set light.pin=1 --set light.azimuth=0 --set light.elevation=90)
golden_test(light_evening --size 320x180 --frames 2 --set light.pin=1 --set light.azimuth=300 --set light.elevation=25)
golden_test(light_grazing --size 320x180 --frames 2 --set light.pin=1 --set light.azimuth=125 --set light.elevation=6)

# Shadows on make a visibly darker frame than shadows off (same frame otherwise).
foreach(on 0 1)
  add_test(NAME golden.shadow_darker.render_${on} COMMAND ${TRIBBLES_EXE} --headless --no-music --size 320x180
    --frames 30 --set shadow.enabled=${on} --screenshot ${GOLDEN_OUT}/shadow_enabled_${on}.png)
  set_tests_properties(golden.shadow_darker.render_${on} PROPERTIES FIXTURES_SETUP shadow_frames LABELS golden)
endforeach()
add_test(NAME golden.shadow_darker COMMAND image_tool darker ${GOLDEN_OUT}/shadow_enabled_1.png
  ${GOLDEN_OUT}/shadow_enabled_0.png 0.02)
set_tests_properties(golden.shadow_darker PROPERTIES FIXTURES_REQUIRED shadow_frames LABELS golden)

# shadow.enabled=0 renders no map; a pinned light over still casters renders
# it once and keeps it (shadow.cache); the stats carry the shadow section.
add_test(NAME golden.shadow_off_stats COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=--size;160x90;--frames;10;--set;shadow.enabled=0" -DOUT=${GOLDEN_OUT}/shadow_off.json
  "-DEXPECT=shadow.enabled=OFF;shadow.renders=^0$;shadow.frames=^0$;gl_errors=^0$"
  -P ${GOLDEN_DIR}/check_stats.cmake)
add_test(NAME golden.shadow_cache_stats COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=--size;160x90;--frames;10;--tribbles;0;--set;light.pin=1;--set;shadow.cache=1"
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
# every SPEC §4 key that exists so far.
add_test(NAME golden.stats_and_gl_errors COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  "-DARGS=--size;160x90;--frames;20;--seed;3" -DOUT=${GOLDEN_OUT}/stats.json
  "-DEXPECT=gl_errors=^0$;renderer=llvmpipe;frames=^20$;size.0=^160$;size.1=^90$;seed=^3$;quality=^high$;frame_ms.median>0;frame_ms.p95>0;frame_ms.max>0;render.draw_calls>0;render.fragments>1000"
  -P ${GOLDEN_DIR}/check_stats.cmake)
set_tests_properties(golden.stats_and_gl_errors PROPERTIES LABELS golden)
