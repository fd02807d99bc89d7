# The demo as both the app and the benchmark run it: the command line, the
# tunables, the world (physics, music, light, camera on one clock) and the
# --stats writer. No window and no frame loop: those are app/'s.
add_library(tribbles_demo STATIC
  options.cpp
  tunables.cpp
  run_stats.cpp
  auto_tunables.cpp
  auto_quality.cpp
  demo_world.cpp)
target_link_libraries(tribbles_demo PUBLIC
  tribbles_core tribbles_camera tribbles_light tribbles_render tribbles_scene tribbles_audio tribbles_physics)
