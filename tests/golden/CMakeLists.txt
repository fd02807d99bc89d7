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
physics_cli_test(200_tribbles 200 720 14400 --fps 6 --set physics.max_steps=30)
physics_cli_test(1000_tribbles 1000 60 1200 --fps 6 --set physics.max_steps=30)
if(TRIBBLES_SLOW_TESTS)
  physics_cli_test(200_tribbles_7200_frames 200 7200 14400)
  physics_cli_test(1000_tribbles_600_frames 1000 600 1200)
endif()
