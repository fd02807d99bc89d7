# --headless=egl: EGL without a window (tests/egl). Where this machine's EGL
# cannot start, the tests that need it print "EGL unavailable here" and are
# skipped; the failure tests below need no working EGL.
add_executable(tribbles_egl_tests egl_context_test.cpp)
target_link_libraries(tribbles_egl_tests PRIVATE tribbles_app GTest::gtest_main)
gtest_discover_tests(tribbles_egl_tests PROPERTIES LABELS egl DISCOVERY_TIMEOUT 60
  SKIP_REGULAR_EXPRESSION "EGL unavailable here")

set(EGL_OUT ${TEST_OUT}/egl)
file(MAKE_DIRECTORY ${EGL_OUT})
add_test(NAME egl.matches_osmesa COMMAND ${CMAKE_COMMAND} -DTRIBBLES=${TRIBBLES_EXE}
  -DIMAGE_TOOL=$<TARGET_FILE:image_tool> -DCHECK_STATS=${PROJECT_SOURCE_DIR}/tests/golden/check_stats.cmake
  -DOUT_DIR=${EGL_OUT}/matches -P ${CMAKE_CURRENT_SOURCE_DIR}/egl_matches_osmesa.cmake)
set_tests_properties(egl.matches_osmesa PROPERTIES LABELS egl TIMEOUT 600
  SKIP_REGULAR_EXPRESSION "EGL unavailable here")

# Where EGL cannot start: exit 1 and one line, before any frame. No vendor
# library (glvnd finds none), a bad display choice, and OpenGL below 3.3
# (Mesa's override makes both of its displays refuse a 3.3 core context).
function(egl_fails name regex)
  add_test(NAME egl.${name} COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${TRIBBLES_EXE};--headless=egl;--frames;1;--size;32x18" -DEXIT=1 "-DSTDERR=^tribbles: ${regex}"
    -DONE_LINE=ON "-DENV=${ARGN}" -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
  set_tests_properties(egl.${name} PROPERTIES LABELS "egl;cli")
endfunction()
egl_fails(no_driver "EGL cannot start: no EGL driver" __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl.json)
egl_fails(bad_display_choice "EGL cannot start: TRIBBLES_EGL_DISPLAY='gbm' is not device or surfaceless"
  TRIBBLES_EGL_DISPLAY=gbm)
egl_fails(gl_too_old "EGL cannot start: .*no OpenGL 3.3 core context" MESA_GL_VERSION_OVERRIDE=3.2)
add_test(NAME cli.headless_unknown_api COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${TRIBBLES_EXE};--headless=vulkan" -DEXIT=2
  "-DSTDERR=--headless: 'vulkan' is not osmesa or egl" -DONE_LINE=ON -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
set_tests_properties(cli.headless_unknown_api PROPERTIES LABELS "egl;cli")

# scripts/gpu_check.sh up to the point that needs a GPU: pack, then the quick run.
add_test(NAME egl.gpu_check_quick COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gpu_check_quick.sh ${CMAKE_BINARY_DIR}
  ${EGL_OUT}/gpu_check)
set_tests_properties(egl.gpu_check_quick PROPERTIES LABELS egl TIMEOUT 1800 SKIP_RETURN_CODE 77) # it builds the lean bundle first

# --record through EGL: a PNG per frame, drawn (not blank).
add_test(NAME egl.record COMMAND sh -c "rm -rf '${EGL_OUT}/record' && \
  if ! '${TRIBBLES_EXE}' --headless=egl --no-music --frames 2 --size 64x36 --record '${EGL_OUT}/record' 2>'${EGL_OUT}/record.err'; \
  then grep -q 'EGL cannot start' '${EGL_OUT}/record.err' && echo 'EGL unavailable here' && exit 0; cat '${EGL_OUT}/record.err'; exit 1; fi && \
  '$<TARGET_FILE:image_tool>' not-blank '${EGL_OUT}/record/frame_000001.png' 64x36")
set_tests_properties(egl.record PROPERTIES LABELS egl SKIP_REGULAR_EXPRESSION "EGL unavailable here")

# Under EGL the screen is an FBO: a pass that binds framebuffer 0 would draw
# into nothing. Passes bind gl::screen_framebuffer() instead; only the
# platforms, which own the screen, may name 0 (the window's).
add_test(NAME egl.no_pass_binds_framebuffer_zero
  COMMAND sh -c "! grep -rnE 'glBindFramebuffer\\((GL_FRAMEBUFFER|GL_DRAW_FRAMEBUFFER|GL_READ_FRAMEBUFFER), *0\\)' '${PROJECT_SOURCE_DIR}/src' | grep -v '/src/platform/'")
set_tests_properties(egl.no_pass_binds_framebuffer_zero PROPERTIES LABELS "egl;cli")
