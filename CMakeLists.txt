# Tribbles: furry balls, shell fur, shadow maps, Bullet physics, OpenAL music.
# Every dependency is a Debian package found through find_package/pkg-config;
# nothing is vendored or downloaded.
cmake_minimum_required(VERSION 3.22)
project(tribbles VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRIBBLES_BUILD_TESTS "Build the test suite" ON)
option(TRIBBLES_DOUBLE_PRECISION "Link Bullet's double-precision libraries" OFF)
option(TRIBBLES_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TRIBBLES_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(TRIBBLES_VIDEO "--record FILE.mp4/.mkv/.webm through FFmpeg (OFF: PNG folders only, no FFmpeg)" ON)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(TRIBBLES_FUZZ) # coverage feedback from every library, not just the targets
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(TRIBBLES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(GLEW REQUIRED)
find_package(glm REQUIRED)
find_package(OpenAL REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)  # --headless=egl (libegl-dev)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(TRIBBLES_DOUBLE_PRECISION)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
else()
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
endif()
include(cmake/TribblesImgui.cmake) # Dear ImGui: the tweak panel

# Where the running program finds shaders/ and assets/ when it is not installed.
set(TRIBBLES_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# Executables land in the build folder itself: build/tribbles.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_subdirectory(src)
add_subdirectory(tools)

# A sanitized build gives every executable the sanitizer defaults it needs
# (tests/sanitizers/sanitizer_defaults.cpp: Mesa's own one-time allocations
# are not leaks of ours).
function(add_sanitizer_defaults dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_sources(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizers/sanitizer_defaults.cpp)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    add_sanitizer_defaults(${sub})
  endforeach()
endfunction()

include(GNUInstallDirs)
install(TARGETS tribbles RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY shaders assets DESTINATION ${CMAKE_INSTALL_DATADIR}/tribbles)

if(TRIBBLES_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(TRIBBLES_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TRIBBLES_SANITIZE)
  add_sanitizer_defaults(${PROJECT_SOURCE_DIR})
endif()
