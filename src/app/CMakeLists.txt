# The application: the frame loop in a window or headless, its keys and its
# quit signal (a library, so tests link it).
add_library(tribbles_app STATIC
  quit_signal.cpp
  controls.cpp
  overlay_figures.cpp
  panel_host.cpp
  auto_host.cpp
  app.cpp)
target_link_libraries(tribbles_app PUBLIC tribbles_demo tribbles_platform tribbles_record tribbles_ui)
