# Configures nothing but the project's Dear ImGui check (cmake/TribblesImgui.cmake),
# so tests/cmake/imgui_package_test.cmake can hide or break the package.
cmake_minimum_required(VERSION 3.22)
project(tribbles_imgui_probe LANGUAGES C CXX)
find_package(PkgConfig REQUIRED)
include(${TRIBBLES_SOURCE_DIR}/cmake/TribblesImgui.cmake)
message(STATUS "imgui probe: Dear ImGui ${IMGUI_VERSION} builds")
