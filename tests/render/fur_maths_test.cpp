// The shaders' cheaper forms of pow and sin, run on the GL (transform
// feedback, no rasterising) against the functions they stand for:
// encode_display() (lighting.glsl) against encode_display_exact() over every
// linear value the shoulder folds into [0, 1), and sin_turns()
// (fur_hair.glsl) against sin over several turns. A probe vertex shader
// beside copies of the shaders it includes evaluates both at each input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include <unistd.h>

#include "gfx/gl_handles.h"
#include "gfx/shader.h"
#include "platform/platform.h"
#include "transform_feedback.h"

using namespace tribbles;

namespace {

constexpr const char* kProbeVert = R"(#version 330 core
#include "frame.glsl"
#include "lighting.glsl"
#include "fur_hair.glsl"
layout(location = 0) in float a_x;
out vec4 v_out; // xyz: encode_display - encode_display_exact at (x, x/2, 4x); w: sin_turns(x) - sin(2 pi x)
void main() {
    vec3 c = vec3(a_x, 0.5 * a_x, 4.0 * a_x);
    v_out = vec4(encode_display(c) - encode_display_exact(c), sin_turns(a_x) - sin(6.2831853 * a_x));
    gl_Position = vec4(0.0);
}
)";
constexpr const char* kProbeFrag = "#version 330 core\nout vec4 o_color;\nvoid main() { o_color = vec4(1.0); }\n";

// A folder holding the probe and the shaders it includes, copied from the source.
std::string probe_shader_dir() {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("tribbles_fur_maths_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (const char* f : {"frame.glsl", "lighting.glsl", "sky_light.glsl", "fur_hair.glsl"})
        fs::copy_file(fs::path(TRIBBLES_SOURCE_DIR) / "shaders" / f, dir / f, fs::copy_options::overwrite_existing);
    std::ofstream(dir / "probe.vert") << kProbeVert;
    std::ofstream(dir / "probe.frag") << kProbeFrag;
    return dir.string();
}

} // namespace

TEST(FurMaths, CheapPowAndSineStayWithinTheirBounds) {
    std::string error;
    PlatformDesc pd;
    pd.width = pd.height = 16;
    const std::unique_ptr<Platform> platform = create_headless_platform(pd, &error);
    ASSERT_TRUE(platform) << error;
    const gl::Program program = gl::build_program({probe_shader_dir(), "probe", {}}, {"v_out"}, &error);
    ASSERT_TRUE(program) << error;
    // x from 0 to 3 (the colours reach 12: far up the shoulder), and sines over three turns each way.
    std::vector<float> xs;
    for (int i = 0; i <= 30000; ++i) xs.push_back(3.0f * float(i) / 30000);
    for (int i = 0; i <= 30000; ++i) xs.push_back(-3.0f + 6.0f * float(i) / 30000);
    glUseProgram(program.get());
    const std::vector<float> out = test::capture_points(xs, 1, {{0, 1, 0}}, 4);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    double encode = 0, sine = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        if (xs[i] >= 0)
            for (int c = 0; c < 3; ++c) encode = std::max(encode, double(std::fabs(out[i * 4 + std::size_t(c)])));
        sine = std::max(sine, double(std::fabs(out[i * 4 + 3])));
    }
    std::printf("encode_display: within %.3f/255; sin_turns: within %.5f\n", encode * 255, sine);
    EXPECT_LT(encode, 0.16 / 255);
    EXPECT_LT(sine, 0.0012);
}
