# The run-time-against-error benchmark (`tribbles --bench`) and its pieces.
add_library(tribbles_bench STATIC
  plot.cpp)
target_include_directories(tribbles_bench PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tribbles_bench PUBLIC tribbles_core PRIVATE PkgConfig::STB)
