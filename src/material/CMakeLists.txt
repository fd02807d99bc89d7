# Surface detail generated at start-up, without GL: the sine relief that is
# the room's tangent-space normal map.
add_library(tribbles_material STATIC
  sine_relief.cpp)
target_include_directories(tribbles_material PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tribbles_material PUBLIC glm::glm tribbles_core)
