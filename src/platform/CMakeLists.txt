# The ways to get an OpenGL context: a GLFW window (GLX), OSMesa into memory,
# and EGL without a window (a GPU where there is one). Everything above this
# folder sees only platform.h.
add_library(tribbles_platform STATIC
  glfw_platform.cpp
  osmesa_platform.cpp
  egl_platform.cpp
  headless_platform.cpp)
target_link_libraries(tribbles_platform
  PUBLIC tribbles_core tribbles_gfx
  PRIVATE glfw PkgConfig::EGL tribbles::imgui ${CMAKE_DL_LIBS}) # imgui: its GLFW backend
# OSMesa's header only: the library is opened at run time (osmesa_platform.cpp).
target_include_directories(tribbles_platform PRIVATE ${OSMESA_INCLUDE_DIRS})
