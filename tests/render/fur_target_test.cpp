// Fur at reduced resolution (fur.scale, render/fur_target.h) drawn for real:
// composited onto the full-resolution frame it stays close to the shells
// drawn at full resolution, and the depth-aware upsample keeps an opaque
// surface in front of fur crisp (no fur bleeds onto it from the coarser
// pixels behind).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "bench/region_error.h"
#include "core/ssim.h"
#include "render/fur_target.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

constexpr int kWidth = 320, kHeight = 240;

struct Shot {
    Image image;
    std::vector<std::uint8_t> coverage;
};

// Two tribbles, the nearer one overlapping the farther.
Shot still(const char* scale, const char* min_height = "fur.scale_min_height=1", const char* sharpen = "fur.scale_sharpen=1",
           const char* extra = "fur.scale_tile=8") {
    const std::string set = std::string("fur.scale=") + scale;
    RenderHarness h(kWidth, kHeight, {"fur.lod=0", "fur.mesh_error_px=0", min_height, sharpen, extra, set.c_str()});
    EXPECT_TRUE(h.ok()) << h.error();
    FrameView v = h.view(glm::vec3(0.0f, 0.5f, 1.6f), glm::vec3(0.0f, 0.2f, 0.0f), glm::vec3(0.5f, 0.8f, 0.35f));
    v.bodies.push_back(tribble(glm::vec3(0.3f, 0.25f, -0.8f), 0.25f, glm::vec3(0.5f, 0.35f, 0.15f), 2));
    v.bodies.push_back(tribble(glm::vec3(-0.05f, 0.2f, 0.0f), 0.2f, glm::vec3(0.8f, 0.8f, 0.75f), 1));
    Shot s;
    s.image = h.render(v);
    s.coverage = h.coverage();
    return s;
}

PixelMask none() { return PixelMask{kWidth, kHeight, std::vector<std::uint8_t>(kWidth * kHeight, 0)}; }

} // namespace

TEST(FurTarget, AFrameKeptAtFullResolutionReadsTheHairAsFullResolution) {
    // 240 rows, below fur.scale_min_height: drawn at full resolution, so
    // fur.scale_sharpen must not sharpen its hair either.
    const Shot full = still("1"), kept = still("0.5", "fur.scale_min_height=360", "fur.scale_sharpen=1");
    ASSERT_EQ(full.image.rgba.size(), kept.image.rgba.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < full.image.rgba.size(); ++i) differ += full.image.rgba[i] != kept.image.rgba[i];
    EXPECT_EQ(differ, 0u) << "channels that differ from full resolution's";
}

TEST(FurTarget, HalfResolutionFurCompositesCloseToFullResolution) {
    const Shot full = still("1"), half = still("0.5");
    const PixelMask fur = dilate(PixelMask{kWidth, kHeight, full.coverage}, 2);
    const FrameError e = frame_error(full.image, half.image, fur, none());
    EXPECT_GT(e.fur.pixels, 5000);
    // Hair strands at half resolution lose their finest contrast, not their
    // colour, light or coverage (premultiplied shells composite exactly).
    EXPECT_GE(e.fur.ssim, 0.92) << "fur-region SSIM against full-resolution fur";
    EXPECT_GE(e.fur.psnr, 34.0);
}

TEST(FurTarget, CompositeOverCoverageTilesIsTheSameImage) {
    // Trimmed to the tiles (or single pixels) whose taps reach coverage, the
    // composite leaves every channel as over the whole rectangles.
    const Shot all = still("0.5", "fur.scale_min_height=1", "fur.scale_sharpen=1", "fur.scale_tile=0");
    for (const char* tile : {"fur.scale_tile=1", "fur.scale_tile=8"}) {
        const Shot trimmed = still("0.5", "fur.scale_min_height=1", "fur.scale_sharpen=1", tile);
        ASSERT_EQ(all.image.rgba.size(), trimmed.image.rgba.size());
        std::size_t differ = 0;
        for (std::size_t i = 0; i < all.image.rgba.size(); ++i) differ += all.image.rgba[i] != trimmed.image.rgba[i];
        EXPECT_EQ(differ, 0u) << tile << ": channels that differ from the composite over the whole rectangles";
    }
}

TEST(FurTarget, DepthReadBackAndReducedOnTheCpuIsTheSameImage) {
    // The harness's frame (OSMesa's, stencil marked) has no depth texture:
    // its depth is read back, or copied by a blit and reduced by a pass.
    const Shot copied = still("0.5", "fur.scale_min_height=1", "fur.scale_sharpen=1", "fur.scale_read_back=0");
    const Shot read = still("0.5", "fur.scale_min_height=1", "fur.scale_sharpen=1", "fur.scale_read_back=1");
    ASSERT_EQ(copied.image.rgba.size(), read.image.rgba.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < copied.image.rgba.size(); ++i) differ += copied.image.rgba[i] != read.image.rgba[i];
    EXPECT_EQ(differ, 0u) << "channels that differ from the blit's copy reduced on the GPU";
}

namespace {

// A flat stand-in for shells: one triangle over the viewport at depth 0.5.
const char* kQuadVert = "#version 330 core\nvoid main() { vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0,"
                        " float((gl_VertexID & 2) << 1) - 1.0); gl_Position = vec4(p, 0.0, 1.0); }\n";
const char* kQuadFrag = "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0, 1.0, 1.0, 0.8); }\n";

// A 64 x 64 scene (black; depth 0.9, columns below `near_columns` at 0.2)
// with "fur" at depth 0.5 drawn through a FurTarget at half resolution over
// `rects`; `stencil` marks with the composite (the scene's depth is then
// copied, not read in place). The red channel of every pixel.
struct FlatScene {
    RenderHarness h{64, 64};
    std::string error;
    gl::Program flat;
    gl::VertexArray empty;
    gl::Framebuffer fbo;
    gl::Texture color, depth;

    FlatScene() {
        if (!h.ok()) return;
        h.render(h.view(glm::vec3(0.0f, 0.5f, 2.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f))); // frame uniforms
        const std::string dir = ::testing::TempDir();
        std::ofstream(dir + "/flat.vert") << kQuadVert;
        std::ofstream(dir + "/flat.frag") << kQuadFrag;
        flat = gl::build_program({dir, "flat", {}}, &error);
        empty = gl::make_vertex_array("flat");
        fbo = gl::make_framebuffer("scene");
        color = gl::make_texture(GL_TEXTURE_2D, "scene colour");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        depth = gl::make_texture(GL_TEXTURE_2D, "scene depth");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 64, 64, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, nullptr);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color.get(), 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, depth.get(), 0);
    }
    bool ok() const { return h.ok() && flat; }

    std::vector<int> draw(int near_columns, const std::vector<PixelRect>& rects, bool stencil, int tile) {
        gl::PassState scene = gl::target_state(fbo.get(), 64, 64);
        gl::apply(scene);
        glClearColor(0, 0, 0, 1);
        glClearDepth(0.9);
        glClearStencil(0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, near_columns, 64);
        glClearDepth(0.2);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        glClearDepth(1.0);
        if (stencil) scene.stencil_mark = 1;
        FurTarget target;
        EXPECT_TRUE(target.init(std::string(TRIBBLES_SOURCE_DIR) + "/shaders", &error)) << error;
        gl::PassState shells;
        EXPECT_TRUE(target.begin(scene, 0.5f, rects, true, &shells));
        shells.depth_test = gl::DepthTest::LessEqual;
        shells.depth_write = false;
        shells.cull = gl::Cull::Off;
        gl::apply(shells);
        glUseProgram(flat.get());
        glBindVertexArray(empty.get());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        target.composite(scene, tile);
        std::vector<std::uint8_t> px(64 * 64 * 4);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.get());
        glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        std::vector<int> red(64 * 64);
        for (std::size_t i = 0; i < red.size(); ++i) red[i] = px[i * 4];
        return red;
    }
};

} // namespace

TEST(FurTarget, NearSurfaceEdgeStaysCrispInFrontOfFurBehindIt) {
    FlatScene f;
    ASSERT_TRUE(f.ok()) << f.error;
    // Column 30 starts a low-resolution texel, so its fur is one bilinear
    // tap of column 29. Read in place and copied alike.
    for (int run = 0; run < 4; ++run) {
        const bool stencil = run & 1;
        const std::vector<int> red = f.draw(30, {}, stencil, run < 2 ? 0 : 8);
        for (int y = 0; y < 64; ++y) {
            for (int x = 0; x < 30; ++x) ASSERT_EQ(red[y * 64 + x], 0) << "fur over the near surface at " << x << "," << y;
            // 0.8 white over black: 204; the column at the edge may lose a tap.
            for (int x = 32; x < 64; ++x) ASSERT_NEAR(red[y * 64 + x], 204, 1) << "fur behind at " << x << "," << y;
        }
    }
}

TEST(FurTarget, CompositesOnlyInsideItsRectangles) {
    FlatScene f;
    ASSERT_TRUE(f.ok()) << f.error;
    const std::vector<PixelRect> rects = {{0, 0, 16, 64}, {16, 32, 48, 48}};
    const auto inside = [&](int x, int y) {
        for (const PixelRect& r : rects)
            if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) return true;
        return false;
    };
    for (int run = 0; run < 4; ++run) { // copied depth or read in place, trimmed to coverage tiles or not
        const bool stencil = run & 1;
        const std::vector<int> red = f.draw(0, rects, stencil, run < 2 ? 0 : 8);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                ASSERT_NEAR(red[y * 64 + x], inside(x, y) ? 204 : 0, 1) << x << "," << y << " run " << run;
    }
}
