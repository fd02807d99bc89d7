# Finds Dear ImGui as Debian packages it (libimgui-dev: one static libimgui.a
# holding the core and every backend, headers under include/imgui) and
# checks that a program using its GLFW and OpenGL 3 backends builds and
# links, so a missing or broken package stops the configure with one clear
# message instead of a link error deep in the build.
# Defines the target tribbles::imgui (core, GLFW and OpenGL 3 backends).
include(CheckCXXSourceCompiles)

set(_tribbles_imgui_install "install Debian's libimgui-dev (scripts/install-deps.sh does)")
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
if(NOT IMGUI_FOUND)
  message(FATAL_ERROR "Dear ImGui was not found (pkg-config imgui): ${_tribbles_imgui_install}. "
                      "The live tweak panel (F2) is built with it.")
endif()

# The backends call GLFW, and the OpenGL 3 one opens libGL with dlopen: both
# after the static library on the link line.
find_package(glfw3 3.3 REQUIRED)
add_library(tribbles_imgui INTERFACE IMPORTED)
set_property(TARGET tribbles_imgui PROPERTY INTERFACE_LINK_LIBRARIES PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
set(CMAKE_REQUIRED_LIBRARIES tribbles_imgui)
set(CMAKE_REQUIRED_QUIET ON)
check_cxx_source_compiles([[
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
int main(int argc, char**) {
    if (argc > 99) { // never run: only has to compile and link
        ImGui::CreateContext();
        ImGui_ImplGlfw_InitForOpenGL(nullptr, true);
        ImGui_ImplOpenGL3_Init("#version 330");
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    return 0;
}]] TRIBBLES_IMGUI_BUILDS)
unset(CMAKE_REQUIRED_LIBRARIES)
unset(CMAKE_REQUIRED_QUIET)
if(NOT TRIBBLES_IMGUI_BUILDS)
  unset(TRIBBLES_IMGUI_BUILDS CACHE) # try again on the next configure
  message(FATAL_ERROR "Dear ImGui ${IMGUI_VERSION} was found (${IMGUI_INCLUDE_DIRS}) but a program using its GLFW "
                      "and OpenGL 3 backends (backends/imgui_impl_glfw.h, imgui_impl_opengl3.h) does not build "
                      "or link against it: ${_tribbles_imgui_install}, version 1.86 or later; "
                      "CMakeFiles/CMakeError.log has the compiler's words.")
endif()

add_library(tribbles::imgui ALIAS tribbles_imgui)
