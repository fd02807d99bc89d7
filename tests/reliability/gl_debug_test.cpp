// The GL hygiene tests (gl_clean.*) pass when a debug run prints nothing and
// counts no error; this shows that such a run would have seen one: on the
// same OSMesa context the demo uses, with gl.debug's KHR_debug output on, a
// deliberate invalid enum reaches the callback and the error count.
#include <gtest/gtest.h>

#include "gfx/gl.h"
#include "gfx/gl_debug.h"
#include "platform/platform.h"

using namespace tribbles;

TEST(GlDebug, ADeliberateErrorIsCaughtOnTheDebugContext) {
    PlatformDesc desc;
    desc.width = 32;
    desc.height = 32;
    desc.debug_context = true;
    std::string error;
    auto platform = create_headless_platform(desc, &error);
    ASSERT_TRUE(platform) << error;
    ASSERT_TRUE(GLEW_KHR_debug) << "no KHR_debug: the hygiene runs would only poll glGetError";
    gl::enable_debug_output();
    EXPECT_EQ(gl::drain_errors("clean start"), 0);
    const std::uint64_t before = gl::error_count();
    testing::internal::CaptureStderr();
    glEnable(0xDEAD); // GL_INVALID_ENUM
    const std::uint64_t after_callback = gl::error_count();
    const int polled = gl::drain_errors("deliberate");
    const std::string printed = testing::internal::GetCapturedStderr();
    EXPECT_EQ(after_callback, before + 1) << "the KHR_debug callback did not count the error";
    EXPECT_EQ(polled, 1);
    EXPECT_NE(printed.find("tribbles: GL error"), std::string::npos) << printed;
}
