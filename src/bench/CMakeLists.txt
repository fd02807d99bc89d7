# The run-time-against-error benchmark (`tribbles --bench`) and its pieces.
add_library(tribbles_bench STATIC
  plot.cpp
  bench_rows.cpp
  region_error.cpp
  perceptual.cpp
  fill_rate.cpp
  render_bench.cpp
  bench_report.cpp
  bench_command.cpp)
target_link_libraries(tribbles_bench PUBLIC tribbles_core tribbles_demo tribbles_platform tribbles_music_bench
  PRIVATE PkgConfig::STB)
