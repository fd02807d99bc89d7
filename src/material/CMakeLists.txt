# Surface detail generated at start-up, without GL: the sine relief that is
# the room's tangent-space normal map.
add_library(tribbles_material STATIC
  sine_relief.cpp)
target_link_libraries(tribbles_material PUBLIC glm::glm tribbles_core)
