// Loads a GLSL program from shaders/<name>.vert and shaders/<name>.frag.
// Files may `#include "other.glsl"` (resolved in the shaders folder); #line
// directives number every file, so a compile error is reported as
// "shaders/fur.frag:42: ..." with the file and line that hold the mistake.
#pragma once
#include <string>
#include <vector>

#include "gfx/gl_handles.h"

namespace tribbles::gl {

struct ProgramDesc {
    std::string shader_dir;            // folder with the .vert/.frag files
    std::string name;                  // base name: "room" -> room.vert + room.frag
    std::vector<std::string> defines;  // "NAME VALUE" lines, inserted after #version
};

// Compiles and links; on failure returns an empty Program and one line (the
// first error, with file and line) in *error.
Program build_program(const ProgramDesc& desc, std::string* error);
// The same, with these vertex outputs captured by transform feedback
// (interleaved): tests check what a shader computes against its C++ reference.
Program build_program(const ProgramDesc& desc, const std::vector<std::string>& feedback_varyings, std::string* error);

// Uniform location by name; -1 (ignored by glUniform*) when the linker
// optimised the uniform away.
inline GLint uniform(const Program& p, const char* name) { return glGetUniformLocation(p.get(), name); }

// Exposed for tests: turns a driver log into "file:line: message" lines given
// the file behind each #line source number.
std::string map_shader_log(const std::string& log, const std::vector<std::string>& files);

} // namespace tribbles::gl
