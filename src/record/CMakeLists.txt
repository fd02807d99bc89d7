# Recording what the demo renders: a folder of PNG frames, or a video file
# with the music muxed in (FFmpeg's libraries: libavformat muxes, libavcodec
# encodes, libswscale converts RGBA to YUV, libswresample converts the
# track's samples to what the audio encoder takes). tribbles_record_target is
# the pure part (which container a path asks for), linked by the option tests.
# -DTRIBBLES_VIDEO=OFF leaves FFmpeg out (its libraries and their codecs are
# ~150 MB, too much for the bundle scripts/gpu_check.sh carries to a lent
# GPU): video files are then refused with one line, PNG folders still work.
add_library(tribbles_record STATIC
  record_target.cpp
  audio_track_source.cpp
  png_sequence.cpp
  record_progress.cpp
  recorder.cpp)
target_link_libraries(tribbles_record PUBLIC tribbles_core tribbles_audio)
if(TRIBBLES_VIDEO)
  pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET
    libavformat>=59 libavcodec>=59 libswscale>=6 libswresample>=4 libavutil>=57)
  target_sources(tribbles_record PRIVATE
    av_error.cpp
    media_file.cpp
    encoder_stream.cpp
    video_stream_encoder.cpp
    audio_stream_encoder.cpp
    video_recorder.cpp)
  target_link_libraries(tribbles_record PRIVATE PkgConfig::FFMPEG)
else()
  target_sources(tribbles_record PRIVATE video_sink_off.cpp)
endif()
