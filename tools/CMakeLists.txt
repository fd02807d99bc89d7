# Tools built with the project: the music generator (needs libvorbisenc from
# libvorbis-dev; without it the tool is skipped and the committed track is
# used as is) and the music benchmark table.
pkg_check_modules(VORBISENC IMPORTED_TARGET vorbisenc vorbis ogg)
if(VORBISENC_FOUND)
  add_executable(tribbles-music-gen music_generator/main.cpp)
  target_link_libraries(tribbles-music-gen PRIVATE tribbles_synth PkgConfig::VORBISENC)
  # Rewrites assets/music/tribble_groove.{ogg,beats.txt} on purpose (like
  # update-goldens): the committed files are what the demo plays.
  add_custom_target(music-asset
    COMMAND tribbles-music-gen ${PROJECT_SOURCE_DIR}/assets/music/tribble_groove
    DEPENDS tribbles-music-gen COMMENT "Regenerating assets/music/tribble_groove")
else()
  message(STATUS "libvorbisenc (libvorbis-dev) not found: tribbles-music-gen is not built")
endif()
