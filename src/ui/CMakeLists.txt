# The live tweak panel (F2): Dear ImGui on the window's context, the view of
# the tunables it edits, and the frame history its graphs show.
add_library(tribbles_ui STATIC
  imgui_layer.cpp
  tunable_view.cpp
  frame_history.cpp
  frame_graph.cpp
  tweak_panel.cpp)
target_link_libraries(tribbles_ui
  PUBLIC tribbles_core tribbles_demo tribbles_camera tribbles_render tribbles_platform
  PRIVATE tribbles::imgui)
