# Pure logic shared by every subsystem: clock, tunables, random numbers,
# images, JSON, file locations, view frustum planes. No GL, no window, no audio.
add_library(tribbles_core STATIC
  fixed_step_clock.cpp
  tunable.cpp
  image.cpp
  image_compare.cpp
  ssim.cpp
  json_writer.cpp
  data_paths.cpp
  summary_stats.cpp
  closed_bspline.cpp
  frustum.cpp)
# The one include root ("core/...", "fur/..."): every library links core, so
# each gets it from here.
target_include_directories(tribbles_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tribbles_core PUBLIC glm::glm PRIVATE PkgConfig::STB)
target_compile_definitions(tribbles_core PRIVATE
  TRIBBLES_SOURCE_DATA_DIR="${TRIBBLES_SOURCE_DATA_DIR}")
