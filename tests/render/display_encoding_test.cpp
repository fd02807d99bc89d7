// encode_display (shaders/lighting.glsl) on the GL against its definition:
// the shoulder above 0.8, then the 1/2.2 gamma. The shader computes the
// gamma with a polynomial instead of pow() (cheaper on llvmpipe); every
// linear value from 0 to past the shoulder must land within half an 8-bit
// step of the exact curve, so no pixel rounds more than one step away.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "gfx/gl_handles.h"
#include "gfx/shader.h"
#include "platform/platform.h"

using namespace tribbles;

namespace {

// The definition: Reinhard-style shoulder above 0.8, then display gamma.
double exact_encoding(double linear) {
    double c = std::max(linear, 0.0);
    const double over = std::max(c - 0.8, 0.0);
    c = std::min(c, 0.8) + over / (1.0 + over * 5.0);
    return std::pow(c, 1.0 / 2.2);
}

// A folder holding lighting.glsl and what it includes, plus a vertex shader
// that writes encode_display(a_value) out by transform feedback.
std::string probe_shader_dir() {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "tribbles_display_encoding_test";
    fs::create_directories(dir);
    for (const char* f : {"frame.glsl", "lighting.glsl", "sky_light.glsl"})
        fs::copy_file(fs::path(TRIBBLES_SOURCE_DIR) / "shaders" / f, dir / f, fs::copy_options::overwrite_existing);
    std::ofstream(dir / "encode_probe.vert") << "#version 330 core\n#include \"frame.glsl\"\n#include \"lighting.glsl\"\n"
                                                "layout(location = 0) in float a_value;\nout vec3 v_encoded;\n"
                                                "void main() { v_encoded = encode_display(vec3(a_value));"
                                                " gl_Position = vec4(0.0); }\n";
    std::ofstream(dir / "encode_probe.frag") << "#version 330 core\nout vec4 o_color;\nvoid main() { o_color = vec4(1.0); }\n";
    return dir.string();
}

// encode_display's red channel for each value, computed by the GL.
std::vector<float> run_shader(const gl::Program& program, const std::vector<float>& values) {
    GLuint vao = 0, buffers[2] = {0, 0};
    glGenVertexArrays(1, &vao);
    glGenBuffers(2, buffers);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(float)), values.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffers[1]);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, GLsizeiptr(values.size() * 3 * sizeof(float)), nullptr, GL_STATIC_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[1]);
    glUseProgram(program.get());
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, GLsizei(values.size()));
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    std::vector<float> rgb(values.size() * 3);
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(rgb.size() * sizeof(float)), rgb.data());
    glBindVertexArray(0);
    glDeleteBuffers(2, buffers);
    glDeleteVertexArrays(1, &vao);
    std::vector<float> red(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) red[i] = rgb[3 * i];
    return red;
}

} // namespace

TEST(DisplayEncoding, WithinHalfAnEightBitStepOfTheExactCurve) {
    std::string error;
    PlatformDesc pd;
    pd.width = pd.height = 16;
    std::unique_ptr<Platform> platform = create_headless_platform(pd, &error);
    ASSERT_TRUE(platform) << error;
    const gl::Program program = gl::build_program({probe_shader_dir(), "encode_probe", {}}, {"v_encoded"}, &error);
    ASSERT_TRUE(program) << error;
    // Dense in [0, 1.6] (past the shoulder's knee) and log-spaced near black,
    // where the curve is steepest.
    std::vector<float> values;
    for (int i = 0; i <= 4000; ++i) values.push_back(1.6f * float(i) / 4000.0f);
    for (int i = 0; i <= 200; ++i) values.push_back(std::pow(10.0f, -8.0f + 8.0f * float(i) / 200.0f));
    values.push_back(-0.5f); // negative light clamps to black
    const std::vector<float> shader = run_shader(program, values);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    double worst = 0;
    float worst_at = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double e = std::abs(double(shader[i]) - exact_encoding(values[i]));
        if (e > worst) worst = e, worst_at = values[i];
    }
    EXPECT_LT(worst * 255.0, 0.5) << "worst at linear " << worst_at;
    EXPECT_NEAR(shader.back(), 0.0f, 1e-6f);
}
