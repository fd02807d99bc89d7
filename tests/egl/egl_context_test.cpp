// The EGL platform in-process, on whatever EGL this machine has (llvmpipe
// here): frames go to its screen framebuffer and come back from it, the
// screen is the default framebuffer again for the next context, the timer
// rule refuses llvmpipe on a live context, and the GPU counters' ring of
// queries skips frames instead of stalling when results are not read. Skipped
// where EGL cannot start.
#include <gtest/gtest.h>

#include <cmath>

#include "gfx/gl.h"
#include "gfx/gpu_counters.h"
#include "platform/platform.h"

using namespace tribbles;

namespace {

std::unique_ptr<Platform> make_egl(int width, int height) {
    PlatformDesc desc;
    desc.width = width;
    desc.height = height;
    desc.headless_api = HeadlessApi::Egl;
    std::string error;
    auto platform = create_headless_platform(desc, &error);
    if (!platform) std::printf("EGL unavailable here: %s\n", error.c_str());
    return platform;
}

void clear_screen(float r, float g, float b) {
    glBindFramebuffer(GL_FRAMEBUFFER, gl::screen_framebuffer());
    glViewport(0, 0, 64, 32);
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

} // namespace

TEST(EglPlatform, DrawsIntoItsScreenFramebufferAndReadsItBack) {
    auto platform = make_egl(64, 32);
    if (!platform) GTEST_SKIP() << "EGL cannot start";
    EXPECT_STREQ(platform->name(), "egl");
    EXPECT_NE(platform->describe().find("EGL 1."), std::string::npos) << platform->describe();
    ASSERT_NE(gl::screen_framebuffer(), 0u) << "surfaceless EGL has no default framebuffer";
    // Top half red, bottom half green (scissored), so a flipped read shows.
    clear_screen(0, 1, 0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 16, 64, 16);
    clear_screen(1, 0, 0);
    glDisable(GL_SCISSOR_TEST);
    Image img;
    ASSERT_TRUE(platform->read_pixels(&img));
    ASSERT_EQ(img.width, 64);
    ASSERT_EQ(img.height, 32);
    const unsigned char* top = &img.rgba[0];
    const unsigned char* bottom = &img.rgba[std::size_t(31 * 64) * 4];
    EXPECT_EQ(top[0], 255);
    EXPECT_EQ(top[1], 0);
    EXPECT_EQ(bottom[0], 0);
    EXPECT_EQ(bottom[1], 255);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(EglPlatform, TheNextContextDrawsToItsDefaultFramebufferAgain) {
    {
        auto platform = make_egl(16, 16);
        if (!platform) GTEST_SKIP() << "EGL cannot start";
        EXPECT_NE(gl::screen_framebuffer(), 0u);
    }
    EXPECT_EQ(gl::screen_framebuffer(), 0u);
    PlatformDesc desc;
    desc.width = desc.height = 16;
    std::string error;
    auto osmesa = create_headless_platform(desc, &error);
    ASSERT_TRUE(osmesa) << error;
    EXPECT_STREQ(osmesa->name(), "osmesa");
    EXPECT_EQ(gl::screen_framebuffer(), 0u);
}

TEST(GpuCounters, LlvmpipeTimersAreRefusedOnALiveContext) {
    auto platform = make_egl(16, 16);
    if (!platform) GTEST_SKIP() << "EGL cannot start";
    const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "not llvmpipe: " << renderer;
    const gl::TimerTrust t = gl::current_timer_trust();
    EXPECT_FALSE(t.trusted);
    EXPECT_NE(t.reason.find("llvmpipe"), std::string::npos) << t.reason;
}

// llvmpipe answers timer queries (with queueing times), so the GL side of the
// ring runs here when told to trust them: unread results make frames skip.
TEST(GpuCounters, TheRingSkipsFramesInsteadOfStallingAndReadsOldestFirst) {
    auto platform = make_egl(64, 32);
    if (!platform) GTEST_SKIP() << "EGL cannot start";
    gl::GpuCounters counters;
    counters.init(gl::TimerTrust{true, ""});
    ASSERT_TRUE(counters.has_gpu_time());
    for (int frame = 0; frame < 6; ++frame) { // never collected: the ring fills
        counters.begin_frame();
        for (int pass = 0; pass < gl::kMaxTimeMarks; ++pass) {
            clear_screen(0.1f * pass, 0, 0);
            counters.mark();
        }
        counters.mark(); // one more than a frame keeps: ignored
        counters.end_frame();
    }
    EXPECT_EQ(counters.frames_skipped(), 2u);
    glFinish();
    for (int i = 0; i < 4; ++i) {
        const gl::GpuFrameResult r = counters.collect(false); // finished: no wait needed
        ASSERT_TRUE(r.valid) << i;
        EXPECT_TRUE(r.timed);
        EXPECT_EQ(r.marks, gl::kMaxTimeMarks);
        EXPECT_TRUE(std::isfinite(r.gpu_ms) && r.gpu_ms >= 0) << r.gpu_ms;
        for (int m = 1; m < r.marks; ++m) EXPECT_GE(r.mark_ms[m], r.mark_ms[m - 1]) << "timestamps in order";
    }
    EXPECT_FALSE(counters.collect(false).valid) << "only four frames were measured";
    counters.begin_frame(); // slots are free again
    counters.end_frame();
    EXPECT_EQ(counters.frames_skipped(), 2u);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}
