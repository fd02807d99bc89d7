# The passes that draw a frame, in order; each owns its GL objects and sets
# every piece of GL state it relies on.
add_library(tribbles_render STATIC
  renderer.cpp
  coverage_pass.cpp
  float_target.cpp
  render_tunables.cpp
  frame_uniforms.cpp
  room_pass.cpp
  room_mesh.cpp
  room_shadow_reach.cpp
  floor_footprints.cpp
  floor_shadow_tiles.cpp
  body_pass.cpp
  core_coat.cpp
  fur_pass.cpp
  fur_rim_caster.cpp
  fin_pass.cpp
  fur_target.cpp
  fur_march.cpp
  overlay_layout.cpp
  overlay_pass.cpp
  scaled_target.cpp
  scaled_scene.cpp
  shadow_pass.cpp
  light_marker_pass.cpp
  sky_pass.cpp)
target_link_libraries(tribbles_render PUBLIC
  tribbles_gfx tribbles_camera tribbles_scene tribbles_fur tribbles_core tribbles_light tribbles_material
  PRIVATE PkgConfig::STB) # stb_easy_font (header only)
