# Thin helpers over OpenGL: the loader that works under GLX and OSMesa, owned
# GL names, the shader loader, meshes on the GPU, debug output and counters.
add_library(tribbles_gfx STATIC
  gl_loader.cpp
  gl_handles.cpp
  gl_debug.cpp
  shader.cpp
  gpu_mesh.cpp
  gpu_counters.cpp
  pass_state.cpp
  instance_attributes.cpp
  timer_trust.cpp)
target_link_libraries(tribbles_gfx PUBLIC GLEW::GLEW glm::glm tribbles_core tribbles_scene)
