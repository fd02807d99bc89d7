// No per-frame heap allocation on the hot path: after a warm-up, advancing
// the demo world (physics, music beat, light, camera) and drawing a frame
// through the real renderer calls operator new zero times. Counted by
// replacing the global operator new in this test executable only; the GL
// driver's own mallocs are outside the count (they are not ours to avoid).
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "demo/demo_world.h"
#include "demo/tunables.h"
#include "platform/platform.h"
#include "render/renderer.h"

namespace {
std::atomic<long> g_allocations{0};
}

// Both halves are replaced together, so malloc/free pair up.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace tribbles {
namespace {

struct Case {
    const char* quality;
    CameraMode camera;
};

class HotPath : public ::testing::TestWithParam<Case> {};

TEST_P(HotPath, NoAllocationPerFrameAfterWarmUp) {
    std::string error;
    PlatformDesc pd;
    pd.width = 160;
    pd.height = 90;
    std::unique_ptr<Platform> platform = create_headless_platform(pd, &error);
    ASSERT_TRUE(platform) << error;

    Settings settings;
    Quality q;
    ASSERT_TRUE(parse_quality(GetParam().quality, &q));
    settings.apply_quality(q);
    DemoWorldDesc wd;
    wd.camera = GetParam().camera;
    wd.music_path = std::string(TRIBBLES_SOURCE_DIR) + "/assets/music/tribble_groove.ogg";
    DemoWorld world(wd);
    Renderer renderer;
    RendererDesc rd = renderer_desc(settings.values(), std::string(TRIBBLES_SOURCE_DIR) + "/shaders", world.room());
    rd.wait_for_counters = true;
    ASSERT_TRUE(renderer.init(rd, &error)) << error;
    ASSERT_TRUE(world.init(settings.values(), &error)) << error;

    FrameView view;
    const InputFrame input;
    const auto frame = [&] {
        world.update(1.0 / 60, input, pd.width, pd.height, &view);
        RenderCounters counters;
        renderer.draw(view, &counters);
        renderer.collect_counters();
    };
    // Warm-up: buffers grow to their working size (most shells, most bodies).
    for (int i = 0; i < 120; ++i) frame();
    const long before = g_allocations.load();
    for (int i = 0; i < 60; ++i) frame();
    EXPECT_EQ(g_allocations.load() - before, 0) << "operator new calls in 60 frames after warm-up";
}

INSTANTIATE_TEST_SUITE_P(Presets, HotPath,
                         ::testing::Values(Case{"high", CameraMode::Flight}, Case{"low", CameraMode::Follow}),
                         [](const auto& info) { return std::string(info.param.quality); });

} // namespace
} // namespace tribbles
