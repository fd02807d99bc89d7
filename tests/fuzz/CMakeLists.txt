# libFuzzer targets, built only with clang (-DTRIBBLES_FUZZ=ON); run_fuzzers.sh
# configures such a build beside the normal one and runs each target for a
# bounded time over its seed corpus. Crashes found are fixed and their inputs
# kept in corpus/<target>/ as regression inputs.
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
function(fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
endfunction()

fuzz_target(fuzz_options tribbles_app)
fuzz_target(fuzz_ogg tribbles_audio)
fuzz_target(fuzz_beat_cache tribbles_audio)
fuzz_target(fuzz_shader_log tribbles_gfx)
target_sources(fuzz_ogg PRIVATE stb_vorbis_instrumented.c)
target_link_libraries(fuzz_ogg PRIVATE PkgConfig::STB)
set_source_files_properties(stb_vorbis_instrumented.c PROPERTIES COMPILE_OPTIONS "-w")
