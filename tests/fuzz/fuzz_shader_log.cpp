// libFuzzer target: map_shader_log() (src/gfx/shader.cpp), which parses the
// driver's compile log to name file and line. The log is text from whatever
// driver runs the demo; the mapping must never throw or crash, and every
// line it yields names a file. The input's first byte picks how many files
// the program had (0..8).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gfx/shader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    std::vector<std::string> files;
    for (int i = 0; i < data[0] % 9; ++i) files.push_back("shaders/f" + std::to_string(i) + ".glsl");
    const std::string log(reinterpret_cast<const char*>(data + 1), size - 1);
    const std::string mapped = tribbles::gl::map_shader_log(log, files); // an exception aborts the fuzzer
    if (!mapped.empty() && mapped.back() != '\n') __builtin_trap();
    return 0;
}
