# Tools built with the project: the music generator and the music benchmark
# table. Both encode Ogg Vorbis with libvorbisenc (libvorbis-dev, in
# scripts/install-deps.sh); without it they are skipped and the committed
# track is used as it is.
pkg_check_modules(VORBISENC IMPORTED_TARGET vorbisenc vorbis ogg)
if(VORBISENC_FOUND)
  add_library(tribbles_ogg_encoder STATIC music_generator/ogg_encoder.cpp)
  target_include_directories(tribbles_ogg_encoder PUBLIC music_generator)
  target_link_libraries(tribbles_ogg_encoder PUBLIC tribbles_synth PkgConfig::VORBISENC)

  add_executable(tribbles-music-gen music_generator/main.cpp)
  target_link_libraries(tribbles-music-gen PRIVATE tribbles_ogg_encoder)
  # Rewrites assets/music/tribble_groove.{ogg,beats.txt} on purpose (like
  # update-goldens): the committed files are what the demo plays.
  add_custom_target(music-asset
    COMMAND tribbles-music-gen ${PROJECT_SOURCE_DIR}/assets/music/tribble_groove
    DEPENDS tribbles-music-gen COMMENT "Regenerating assets/music/tribble_groove")

  add_executable(tribbles-music-bench music_bench/main.cpp)
  target_link_libraries(tribbles-music-bench PRIVATE tribbles_ogg_encoder tribbles_music_bench)
  target_compile_definitions(tribbles-music-bench PRIVATE
    TRIBBLES_DEFAULT_TRACK="${PROJECT_SOURCE_DIR}/assets/music/tribble_groove.ogg")
else()
  message(STATUS "libvorbisenc (libvorbis-dev) not found: tribbles-music-gen and tribbles-music-bench are not built")
endif()
