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
  # The real-music beat corpus (tests/audio/music_corpus.txt): tracker modules
  # from Debian packages rendered with libopenmpt (libopenmpt-dev, a tool
  # and test dependency only; the demo never links it).
  pkg_check_modules(OPENMPT IMPORTED_TARGET libopenmpt)
  if(OPENMPT_FOUND)
    add_executable(tribbles-music-corpus music_corpus/main.cpp)
    target_link_libraries(tribbles-music-corpus PRIVATE tribbles_ogg_encoder PkgConfig::OPENMPT)
  else()
    message(STATUS "libopenmpt (libopenmpt-dev) not found: tribbles-music-corpus and the real-music tests are skipped")
  endif()
else()
  message(STATUS "libvorbisenc (libvorbis-dev) not found: tribbles-music-gen and tribbles-music-bench are not built")
endif()

# A quick A/B of render settings pass by pass (tools/render_probe/main.cpp):
# a tuning aid, not the benchmark of record.
add_executable(tribbles-render-probe render_probe/main.cpp)
target_link_libraries(tribbles-render-probe PRIVATE tribbles_app tribbles_bench)
target_compile_definitions(tribbles-render-probe PRIVATE TRIBBLES_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
