#include "gfx/shader.h"

#include <fstream>
#include <regex>
#include <sstream>

namespace tribbles::gl {
namespace {

bool read_text(const std::string& path, std::string* out) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return false;
    std::ostringstream s;
    s << f.rdbuf();
    *out = s.str();
    return true;
}

// Expands #include lines recursively; every file gets a source number (its
// index in `files`) used in #line so the driver's messages can be mapped back.
bool expand(const std::string& dir, const std::string& file, std::vector<std::string>* files, int depth,
            std::string* out, std::string* error) {
    if (depth > 8) {
        *error = dir + "/" + file + ": #include nested too deep";
        return false;
    }
    std::string text;
    if (!read_text(dir + "/" + file, &text)) {
        *error = "cannot read shader " + dir + "/" + file;
        return false;
    }
    const int number = int(files->size());
    files->push_back(dir + "/" + file);
    std::istringstream lines(text);
    std::string line;
    int line_no = 0;
    static const std::regex include_re(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
    static const std::regex version_re(R"(^\s*#\s*version\b.*)");
    std::smatch m;
    out->append("#line 1 " + std::to_string(number) + "\n");
    while (std::getline(lines, line)) {
        ++line_no;
        if (std::regex_match(line, m, include_re)) {
            if (!expand(dir, m[1], files, depth + 1, out, error)) return false;
            out->append("#line " + std::to_string(line_no + 1) + " " + std::to_string(number) + "\n");
        } else if (std::regex_match(line, version_re)) {
            out->append("\n"); // the loader writes #version itself, first
        } else {
            out->append(line).append("\n");
        }
    }
    return true;
}

GLuint compile(GLenum stage, const std::string& source, const std::vector<std::string>& files, std::string* error) {
    const GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(length > 1 ? length : 1), '\0');
        glGetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
        std::string mapped = map_shader_log(log.c_str(), files);
        *error = mapped.substr(0, mapped.find('\n'));
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

} // namespace

std::string map_shader_log(const std::string& log, const std::vector<std::string>& files) {
    // Mesa: "0:12(7): error: ..."   NVIDIA: "0(12) : error C1008: ..."
    static const std::regex mesa_re(R"(^\s*(\d+):(\d+)\(\d+\):\s*(.*)$)");
    static const std::regex nvidia_re(R"(^\s*(\d+)\((\d+)\)\s*:\s*(.*)$)");
    std::istringstream lines(log);
    std::string line, out;
    std::smatch m;
    while (std::getline(lines, line)) {
        if (line.empty()) continue;
        if (std::regex_match(line, m, mesa_re) || std::regex_match(line, m, nvidia_re)) {
            // The source number is the driver's text: compared as digits, so a
            // number too long for any integer names no file instead of throwing.
            const std::string number = m[1].str();
            const std::size_t index = number.size() <= 6 ? std::size_t(std::stoul(number)) : files.size();
            const std::string file = index < files.size() ? files[index] : "shader source " + number;
            out += file + ":" + m[2].str() + ": " + m[3].str() + "\n";
        } else {
            out += (files.empty() ? std::string("shader") : files.front()) + ": " + line + "\n";
        }
    }
    return out;
}

Program build_program(const ProgramDesc& desc, std::string* error) { return build_program(desc, {}, error); }

Program build_program(const ProgramDesc& desc, const std::vector<std::string>& feedback_varyings, std::string* error) {
    struct Stage {
        GLenum type;
        const char* extension;
    };
    const Stage stages[] = {{GL_VERTEX_SHADER, ".vert"}, {GL_FRAGMENT_SHADER, ".frag"}};
    std::string header = "#version 330 core\n";
    for (const std::string& d : desc.defines) header += "#define " + d + "\n";

    Program program(glCreateProgram());
    label_object(GL_PROGRAM, program.get(), desc.name.c_str());
    GLuint shaders[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
        std::vector<std::string> files;
        std::string body;
        if (!expand(desc.shader_dir, desc.name + stages[i].extension, &files, 0, &body, error) ||
            !(shaders[i] = compile(stages[i].type, header + body, files, error))) {
            if (i == 1) glDeleteShader(shaders[0]);
            return Program();
        }
        glAttachShader(program.get(), shaders[i]);
    }
    if (!feedback_varyings.empty()) {
        std::vector<const char*> names;
        for (const std::string& v : feedback_varyings) names.push_back(v.c_str());
        glTransformFeedbackVaryings(program.get(), GLsizei(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(program.get());
    for (GLuint s : shaders) glDeleteShader(s); // the program keeps them alive
    GLint ok = GL_FALSE;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetProgramInfoLog(program.get(), sizeof log, nullptr, log);
        std::string first(log);
        *error = desc.shader_dir + "/" + desc.name + ": link failed: " + first.substr(0, first.find('\n'));
        return Program();
    }
    return program;
}

} // namespace tribbles::gl
