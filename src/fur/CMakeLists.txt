# Fur logic without GL: the seeded hair layout, bend and tremble math, shell
# level of detail, coat colours, the coat's self-shadow depth. render/fur_pass
# draws with it; tests check it directly.
add_library(tribbles_fur STATIC
  hair_layout.cpp
  fur_bend.cpp
  fur_lod.cpp
  shell_mesh_lod.cpp
  fur_tunables.cpp
  coat_color.cpp
  fur_self_shadow.cpp
  fin_mesh.cpp
  fin_texture.cpp
  fur_screen_tiles.cpp
  fur_coverage_tiles.cpp
  fur_depth_reduce.cpp)
target_link_libraries(tribbles_fur PUBLIC glm::glm tribbles_core tribbles_scene)
