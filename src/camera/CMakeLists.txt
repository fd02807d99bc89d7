# Camera math without GL: the free-fly camera, view frustum planes.
add_library(tribbles_camera STATIC
  free_fly_camera.cpp
  frustum.cpp)
target_include_directories(tribbles_camera PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tribbles_camera PUBLIC glm::glm tribbles_core)
