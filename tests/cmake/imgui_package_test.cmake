# The Dear ImGui check stops the configure with a message that names the
# package: (1) with the package hidden from pkg-config, (2) with a broken one
# (its .pc file points at headers that are not there), and (3) it passes with
# the package as installed, so (1) and (2) fail for the reason given.
# Usage: cmake -DSOURCE=<repo> -DWORK=<scratch dir> -P imgui_package_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/empty_pc ${WORK}/broken_pc ${WORK}/no_headers)
execute_process(COMMAND pkg-config --variable=libdir imgui OUTPUT_VARIABLE libdir OUTPUT_STRIP_TRAILING_WHITESPACE)
file(WRITE ${WORK}/broken_pc/imgui.pc
  "Name: imgui\nDescription: broken on purpose\nVersion: 1.86\n"
  "Libs: -L${libdir} -limgui\nCflags: -I${WORK}/no_headers\n")

function(configure name pc_dir expect_ok pattern)
  set(env "")
  if(pc_dir)
    set(env ${CMAKE_COMMAND} -E env PKG_CONFIG_LIBDIR=${pc_dir} PKG_CONFIG_PATH=)
  endif()
  execute_process(COMMAND ${env} ${CMAKE_COMMAND} -S ${SOURCE}/tests/cmake/imgui_probe -B ${WORK}/${name}
                          -DTRIBBLES_SOURCE_DIR=${SOURCE}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX REPLACE "[ \n]+" " " said "${out}${err}") # CMake wraps its messages
  if(expect_ok AND NOT status EQUAL 0)
    message(FATAL_ERROR "${name}: the probe failed with the package installed:\n${out}${err}")
  elseif(NOT expect_ok AND status EQUAL 0)
    message(FATAL_ERROR "${name}: the configure went through, expected it to stop")
  endif()
  if(NOT said MATCHES "${pattern}")
    message(FATAL_ERROR "${name}: expected /${pattern}/ in:\n${out}${err}")
  endif()
  message(STATUS "${name}: as expected (/${pattern}/)")
endfunction()

configure(hidden ${WORK}/empty_pc FALSE "Dear ImGui was not found.*install Debian's libimgui-dev")
configure(broken ${WORK}/broken_pc FALSE "does not build or link against it: install Debian's libimgui-dev")
configure(installed "" TRUE "imgui probe: Dear ImGui 1\\.[0-9]+ builds")
