// render.floor_shadow_tiles: the floor's shadow lookup only in the screen
// tiles its casters' footprints reach (render/floor_shadow_tiles.h), the
// rest of the floor drawn without it. The frame must be the one with the
// lookup everywhere: a tile left unmarked under a shadow would show it lit.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/image_compare.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

constexpr int kWidth = 320, kHeight = 180;

// Tribbles on the floor and one in the air, their shadows and the walls' on
// the floor; seen from above, and from low among them (footprints reaching
// behind the eye, through the near plane).
FrameView crowd(RenderHarness& h, glm::vec3 light, bool low) {
    FrameView v = low ? h.view({-0.4f, 0.35f, 0.9f}, {0.4f, 0.1f, -1.0f}, light)
                      : h.view({0.0f, 2.6f, 3.2f}, {0.0f, 0.0f, -0.4f}, light);
    const glm::vec3 color(0.6f, 0.45f, 0.3f);
    for (int i = 0; i < 5; ++i)
        v.bodies.push_back(tribble({-1.6f + 0.8f * float(i), i == 2 ? 1.3f : 0.3f, -0.5f + 0.3f * float(i % 2)}, 0.3f,
                                   color, std::uint32_t(i + 1)));
    v.bodies.push_back(tribble({-0.2f, 0.3f, 0.9f}, 0.3f, color, 9)); // beside the low eye
    return v;
}

Image render_with(const char* tiles, glm::vec3 light, bool low) {
    RenderHarness h(kWidth, kHeight, {tiles, "render.floor_footprints=0"});
    EXPECT_TRUE(h.ok()) << h.error();
    return h.ok() ? h.render(crowd(h, light, low)) : Image{};
}

} // namespace

TEST(FloorShadowTiles, FloorLooksAsWithTheLookupEverywhere) {
    // Overhead, low from the side (long shadows, the walls' too), and between.
    for (bool low : {false, true})
        for (glm::vec3 light : {glm::vec3(0.1f, 1.0f, 0.05f), glm::vec3(0.8f, 0.5f, 0.3f), glm::vec3(-0.9f, 0.2f, -0.4f)}) {
            light = glm::normalize(light);
            const Image all = render_with("render.floor_shadow_tiles=0", light, low);
            const ImageDifference d = compare_images(all, render_with("render.floor_shadow_tiles=1", light, low), 8);
            std::printf("%s, light %.2f,%.2f,%.2f: tiles against the lookup everywhere %.1f dB\n",
                        low ? "low eye" : "above", light.x, light.y, light.z, d.psnr_db);
            EXPECT_GT(d.psnr_db, 90.0) << (low ? "low eye" : "above") << " light " << light.x << "," << light.y;
        }
}
