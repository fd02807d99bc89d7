# The physics world (Bullet, single or double precision by
# TRIBBLES_DOUBLE_PRECISION) and its pure-logic parts: spawn layout, jump
# planning, the scripted special tribble, velocity history, step statistics.
# Bullet's headers stay private: nothing outside this folder sees btScalar.
add_library(tribbles_physics STATIC
  physics_config.cpp
  spawn_layout.cpp
  jump_planner.cpp
  scripted_mover.cpp
  log_histogram.cpp
  physics_stats.cpp
  physics_world.cpp
  step_passes.cpp
  physics_bench.cpp)
target_link_libraries(tribbles_physics PUBLIC tribbles_core tribbles_scene glm::glm PRIVATE PkgConfig::BULLET)

# The benchmark as a program: step cost against tribble count, error against
# time step; prints a table and writes JSON (the bench issue's "physics").
add_executable(tribbles-physics-bench bench_main.cpp)
target_link_libraries(tribbles-physics-bench PRIVATE tribbles_physics)
