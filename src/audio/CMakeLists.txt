# Music. tribbles_synth: the synthesiser of the default track and of the
# beat-tracking test tracks (pure). tribbles_audio: Ogg/Vorbis behind a
# header guard, decoded by libavcodec where the build has FFmpeg
# (TRIBBLES_VIDEO) and by stb_vorbis otherwise, beat analysis (pure),
# OpenAL playback, the demo's Music.
add_library(tribbles_synth STATIC
  synth/track_synth.cpp
  synth/test_tracks.cpp
  synth/default_track.cpp)
target_link_libraries(tribbles_synth PUBLIC tribbles_core)

find_package(Threads REQUIRED)
add_library(tribbles_audio STATIC
  analysis/real_fft.cpp
  analysis/onset_envelope.cpp
  analysis/tempo_path.cpp
  analysis/tempo_state_path.cpp
  analysis/beat_tracker.cpp
  analysis/beat_track.cpp
  analysis/beat_analyzer.cpp
  analysis/beat_eval.cpp
  ogg/vorbis_headers.cpp
  ogg/ogg_guard.cpp
  ogg/ogg_packet_reader.cpp
  decode/stb_vorbis_decoder.cpp
  decode/pcm_s16.cpp
  vorbis_reader.cpp
  decode_ahead.cpp
  track_analysis.cpp
  beat_cache.cpp
  audio_device.cpp
  music_player.cpp
  music.cpp)
target_link_libraries(tribbles_audio PUBLIC tribbles_core PRIVATE PkgConfig::STB OpenAL::OpenAL Threads::Threads)
if(TRIBBLES_VIDEO)
  pkg_check_modules(AVCODEC REQUIRED IMPORTED_TARGET libavcodec>=59 libavutil>=57)
  target_sources(tribbles_audio PRIVATE decode/av_vorbis_decoder.cpp)
  target_compile_definitions(tribbles_audio PRIVATE TRIBBLES_HAVE_AVCODEC)
  target_link_libraries(tribbles_audio PRIVATE PkgConfig::AVCODEC)
endif()

# The music benchmark (bench.json's "music" section): accuracy and speed of
# the analysis, peak memory, aubio for comparison.
add_library(tribbles_music_bench STATIC bench/music_bench.cpp bench/corpus_bench.cpp bench/aubio_peer.cpp)
target_link_libraries(tribbles_music_bench PUBLIC tribbles_audio tribbles_synth)
