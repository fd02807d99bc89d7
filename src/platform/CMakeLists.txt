# The two ways to get an OpenGL context: a GLFW window (GLX) and OSMesa into
# memory. Everything above this folder sees only platform.h.
add_library(tribbles_platform STATIC
  glfw_platform.cpp
  osmesa_platform.cpp)
target_link_libraries(tribbles_platform
  PUBLIC tribbles_core tribbles_gfx
  PRIVATE glfw PkgConfig::OSMESA tribbles::imgui) # ImGui's GLFW backend
