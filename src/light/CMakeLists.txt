# The travelling light without GL: its path on the demo clock, the shadow
# camera's stable basis, and the orthographic frustum fitted to what is seen.
add_library(tribbles_light STATIC
  light_path.cpp
  light_basis.cpp
  shadow_frustum.cpp
  shadow_map_size.cpp)
target_link_libraries(tribbles_light PUBLIC glm::glm tribbles_core tribbles_camera tribbles_scene)
