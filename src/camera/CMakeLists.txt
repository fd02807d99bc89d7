# Camera math without GL: the camera modes (free fly, flight, follow), the rig
# that switches and blends them.
add_library(tribbles_camera STATIC
  camera_pose.cpp
  free_fly_camera.cpp
  flight_camera.cpp
  follow_camera.cpp
  camera_rig.cpp)
target_link_libraries(tribbles_camera PUBLIC glm::glm tribbles_core tribbles_scene)
