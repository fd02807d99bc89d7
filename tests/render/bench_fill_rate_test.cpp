// The benchmark's fill-rate probe (bench/fill_rate.h) measures what it
// means to whatever the frames before it left in the context: every quad's
// every fragment passes the depth test and is shaded and blended, and is
// counted as the rows count theirs. Counts and state are asserted, never
// time.
#include <gtest/gtest.h>

#include "bench/fill_rate.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

constexpr int kWidth = 64, kHeight = 32;

std::string shader_dir() { return std::string(TRIBBLES_SOURCE_DIR) + "/shaders"; }

// State a frame can leave behind that would make the probe's fragments
// fail, vanish or cost another amount: a depth buffer nearer than the
// quads (the zeros of a new buffer are one), then writes off as the fur
// leaves them; stencil, scissor, viewport, masks, blending, primitives.
void leave_hostile_state() {
    glDepthMask(GL_TRUE);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthMask(GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xFF);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    glViewport(0, 0, 2, 2);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBlendEquation(GL_MAX);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_RASTERIZER_DISCARD);
    glDepthRange(0.0, 0.0);
    glActiveTexture(GL_TEXTURE5);
}

// One round of the probe measured after leave_hostile_state().
class BenchFillRate : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(harness_.ok()) << harness_.error();
        leave_hostile_state();
        std::string error;
        ASSERT_TRUE(measure_fill_rate(shader_dir(), kWidth, kHeight, 1, &f, &error)) << error;
    }
    RenderHarness harness_{kWidth, kHeight};
    FillRate f;
};

} // namespace

TEST_F(BenchFillRate, EveryFragmentPassesAndIsCountedWhateverTheFramesLeft) {
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(f.passed_fraction, 1.0) << "of the check quad's fragments passed the depth test";
    // Every pixel of every quad shaded; llvmpipe counts whole 4x4 blocks, so
    // the blocks both triangles of a quad touch count twice (12% here).
    const double pixels = double(f.quads) * kWidth * kHeight;
    EXPECT_GE(f.fragments_per_round, pixels);
    EXPECT_LE(f.fragments_per_round, 1.25 * pixels);
    ASSERT_EQ(f.round_ms.size(), 1u);
    ASSERT_EQ(f.round_cpu_ms.size(), 1u);
    EXPECT_GT(f.round_cpu_ms[0], 0);
    EXPECT_GT(f.fragments_per_second, 0);
}

TEST_F(BenchFillRate, DrawsWithTheFursStateAndGlDefaultsElsewhere) {
    GLint v[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DEPTH_FUNC, v);
    EXPECT_EQ(v[0], GL_LEQUAL);
    GLboolean depth_write = GL_TRUE, color[4] = {0, 0, 0, 0};
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_write);
    EXPECT_FALSE(depth_write);
    glGetBooleanv(GL_COLOR_WRITEMASK, color);
    EXPECT_TRUE(color[0] && color[1] && color[2] && color[3]);
    EXPECT_TRUE(glIsEnabled(GL_BLEND));
    glGetIntegerv(GL_BLEND_EQUATION_RGB, v);
    EXPECT_EQ(v[0], GL_FUNC_ADD);
    glGetIntegerv(GL_POLYGON_MODE, v);
    EXPECT_EQ(v[0], GL_FILL);
    for (GLenum cap : {GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_RASTERIZER_DISCARD, GL_CULL_FACE, GL_FRAMEBUFFER_SRGB,
                       GL_SAMPLE_ALPHA_TO_COVERAGE})
        EXPECT_FALSE(glIsEnabled(cap)) << std::hex << cap;
    glGetIntegerv(GL_ACTIVE_TEXTURE, v);
    EXPECT_EQ(v[0], GL_TEXTURE0);
    glGetIntegerv(GL_SAMPLER_BINDING, v);
    EXPECT_EQ(v[0], 0);
    glGetIntegerv(GL_VIEWPORT, v);
    EXPECT_EQ(v[2], kWidth);
    EXPECT_EQ(v[3], kHeight);
}

TEST(BenchFillState, IsTheFursBlendAndDepth) {
    const gl::PassState s = fill_state(7, kWidth, kHeight);
    EXPECT_EQ(s.framebuffer, 7u);
    EXPECT_EQ(s.viewport[2], kWidth);
    EXPECT_EQ(s.viewport[3], kHeight);
    EXPECT_EQ(s.depth_test, gl::DepthTest::LessEqual);
    EXPECT_FALSE(s.depth_write);
    EXPECT_EQ(s.blend, gl::Blend::Over);
    EXPECT_EQ(s.cull, gl::Cull::Off);
    EXPECT_EQ(s.stencil_mark, -1);
    EXPECT_EQ(s.stencil_skip, -1);
}
