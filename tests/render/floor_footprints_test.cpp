// render.floor_footprints: the floor's shadow lookup only inside the casters'
// footprints (render/floor_footprints.h), the rest of the floor drawn
// without it. The frame must be the one with the lookup everywhere: a
// footprint that missed part of a shadow would leave it lit.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/image_compare.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

constexpr int kWidth = 320, kHeight = 180;

// Tribbles on the floor and one in the air, seen from above, their fur's
// shadows and the walls' on the floor (the coverage marks off: the stencil
// is the room's, as in the app).
FrameView crowd(RenderHarness& h, glm::vec3 light) {
    FrameView v = h.view({0.0f, 2.6f, 3.2f}, {0.0f, 0.0f, -0.4f}, light);
    const glm::vec3 color(0.6f, 0.45f, 0.3f);
    for (int i = 0; i < 5; ++i)
        v.bodies.push_back(tribble({-1.6f + 0.8f * float(i), i == 2 ? 1.3f : 0.3f, -0.5f + 0.3f * float(i % 2)}, 0.3f,
                                   color, std::uint32_t(i + 1)));
    return v;
}

Image render_with(const char* footprints, glm::vec3 light) {
    // The floor's screen tiles off: the lookup everywhere unless footprints.
    RenderHarness h(kWidth, kHeight, {footprints, "render.floor_shadow_tiles=0"}, false, false); // the stencil to the room
    EXPECT_TRUE(h.ok()) << h.error();
    return h.ok() ? h.render(crowd(h, light)) : Image{};
}

} // namespace

TEST(FloorFootprints, FloorLooksAsWithTheLookupEverywhere) {
    // Overhead, low from the side (long shadows, the walls' too), and between.
    for (glm::vec3 light : {glm::vec3(0.1f, 1.0f, 0.05f), glm::vec3(0.8f, 0.5f, 0.3f), glm::vec3(-0.9f, 0.2f, -0.4f)}) {
        light = glm::normalize(light);
        const Image all = render_with("render.floor_footprints=0", light);
        const ImageDifference d = compare_images(all, render_with("render.floor_footprints=1", light), 8);
        std::printf("light %.2f,%.2f,%.2f: footprints against the lookup everywhere %.1f dB, %.4f%% off by 8/255\n",
                    light.x, light.y, light.z, d.psnr_db, 100.0 * d.fraction_off);
        // Tile seams may round the other way (the footprints' own vertices).
        EXPECT_LT(d.fraction_off, 0.0005) << "light " << light.x << "," << light.y << "," << light.z;
        EXPECT_GT(d.psnr_db, 60.0) << "light " << light.x << "," << light.y << "," << light.z;
    }
}
