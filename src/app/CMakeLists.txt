# The application: option parsing and tunables (a library, so tests link it)
# and the executable that wires every subsystem into the frame loop.
add_library(tribbles_app STATIC
  options.cpp
  tunables.cpp
  run_stats.cpp
  quit_signal.cpp
  controls.cpp
  demo_world.cpp
  panel_host.cpp
  app.cpp)
target_link_libraries(tribbles_app PUBLIC
  tribbles_core tribbles_camera tribbles_light tribbles_render tribbles_platform tribbles_scene tribbles_audio
  tribbles_physics tribbles_ui)

add_executable(tribbles main.cpp)
target_link_libraries(tribbles PRIVATE tribbles_app tribbles_bench)
target_compile_definitions(tribbles PRIVATE TRIBBLES_VERSION="${PROJECT_VERSION}")
