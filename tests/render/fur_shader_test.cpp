// The fur shader itself against its C++ reference: shaders/fur.vert runs on
// the GL (transform feedback, no rasterising) for thousands of random shell
// vertices (normal, height, bend, orientation, beat, time), and every world
// position it computes must be fur/fur_bend.cpp's shell_offset() placed the
// same way. The unit tests of fur_bend.cpp (tests/unit/fur_test.cpp) then
// speak for the shader too; a change to one side alone fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "fur/fur_bend.h"
#include "gfx/gl_handles.h"
#include "gfx/shader.h"
#include "platform/platform.h"
#include "render/frame_uniforms.h"
#include "transform_feedback.h"

using namespace tribbles;

namespace {

constexpr float kCore = 0.7f, kDepth = 0.34f;
constexpr int kPoints = 600;

struct Point {
    glm::vec3 n, bend, position;
    float h, radius;
    glm::quat q;
};

glm::vec3 random_unit(Rng& rng) {
    glm::vec3 v;
    do v = glm::vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    while (glm::dot(v, v) < 0.01f || glm::dot(v, v) > 1.0f);
    return glm::normalize(v);
}

std::vector<Point> random_points(Rng& rng) {
    std::vector<Point> p(kPoints);
    for (Point& x : p) {
        x.n = random_unit(rng);
        x.h = float(rng.uniform(0, 1));
        x.bend = random_unit(rng) * float(rng.uniform(0, 1.1));
        x.position = glm::vec3(rng.uniform(-5, 5), rng.uniform(0, 3), rng.uniform(-5, 5));
        x.radius = float(rng.uniform(0.1, 0.6));
        x.q = glm::normalize(glm::quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
    }
    return p;
}

// fur.vert's attributes for one point: a_position, a_uv, then the five instance vec4s.
std::vector<float> vertex_data(const std::vector<Point>& points) {
    std::vector<float> v;
    for (const Point& p : points) {
        const float d[] = {p.n.x, p.n.y, p.n.z, 0.5f, 0.5f, p.position.x, p.position.y, p.position.z, p.radius,
                           p.q.x, p.q.y, p.q.z, p.q.w, p.bend.x, p.bend.y, p.bend.z, p.h, 1, 1, 1, 1, 1, 0, 0.1f, 0};
        v.insert(v.end(), std::begin(d), std::end(d));
    }
    return v;
}

class FurShader : public ::testing::Test {
protected:
    void SetUp() override {
        std::string error;
        PlatformDesc pd;
        pd.width = pd.height = 16;
        platform = create_headless_platform(pd, &error);
        ASSERT_TRUE(platform) << error;
        const gl::ProgramDesc desc{std::string(TRIBBLES_SOURCE_DIR) + "/shaders", "fur", {"FUR_DEPTH_ONLY 1"}};
        program = gl::build_program(desc, {"v_world"}, &error);
        ASSERT_TRUE(program) << error;
        frame.init();
        FrameUniforms::attach(program);
    }
    // World positions fur.vert computes for the points at this beat and time.
    std::vector<glm::vec3> run_shader(const std::vector<Point>& points, float beat, float time);

    std::unique_ptr<Platform> platform;
    gl::Program program;
    FrameUniforms frame;
};

std::vector<glm::vec3> FurShader::run_shader(const std::vector<Point>& points, float beat, float time) {
    FrameView view;
    view.time = time;
    view.beat = beat;
    frame.upload(view);
    glUseProgram(program.get());
    glUniform1i(gl::uniform(program, "u_face_vertices"), 1 << 20);
    glUniform1f(gl::uniform(program, "u_core"), kCore);
    glUniform1f(gl::uniform(program, "u_depth"), kDepth);
    glUniform1f(gl::uniform(program, "u_max_bend"), FurBendParams{}.max_bend);
    glUniform1f(gl::uniform(program, "u_tremble"), FurBendParams{}.tremble);
    glUniform1f(gl::uniform(program, "u_max_inward"), kMaxInwardBend);
    const glm::mat4 identity(1.0f);
    glUniformMatrix4fv(gl::uniform(program, "u_caster_view_projection"), 1, GL_FALSE, &identity[0][0]);

    const std::vector<float> data = vertex_data(points);
    const std::vector<float> captured = test::capture_points(
        data, 25, {{0, 3, 0}, {3, 2, 3}, {4, 4, 5}, {5, 4, 9}, {6, 4, 13}, {7, 4, 17}, {8, 4, 21}}, 3);
    std::vector<glm::vec3> out(points.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::vec3(captured[i * 3], captured[i * 3 + 1], captured[i * 3 + 2]);
    return out;
}

} // namespace

TEST_F(FurShader, ShellPositionsMatchTheCppReference) {
    Rng rng(77);
    const std::vector<Point> points = random_points(rng);
    int checked = 0;
    for (const auto& [beat, time] : {std::pair{0.0f, 1.25f}, {1.0f, 3.5f}, {0.4f, 7.75f}, {0.8f, 0.3f}}) {
        const std::vector<glm::vec3> shader = run_shader(points, beat, time);
        ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        double worst = 0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Point& p = points[i];
            const glm::vec3 model = p.n * (kCore + kDepth * p.h) +
                                    shell_offset(p.n, p.h, p.bend, beat, time, FurBendParams{}) * kDepth;
            const glm::vec3 expected = p.position + p.q * (model * p.radius);
            worst = std::max(worst, double(glm::length(shader[i] - expected)));
            ++checked;
        }
        // Float rounding of sines at these times: well under a micrometre per metre.
        EXPECT_LT(worst, 2e-5) << "beat " << beat << ", time " << time;
    }
    EXPECT_EQ(checked, 4 * kPoints);
}
