# What the world is made of, independent of how it is drawn or simulated:
# the room's boxes (drawn by the renderer, collided with by physics) and
# triangle meshes generated from them, the scripted paths things move along.
add_library(tribbles_scene STATIC
  room.cpp
  mesh_data.cpp
  scripted_paths.cpp)
target_include_directories(tribbles_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tribbles_scene PUBLIC glm::glm tribbles_core)
