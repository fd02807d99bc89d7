// The fur's shadow casters with fur.shadow_solid (a solid coat and the rims
// of the shells above it, render/fur_rim_caster.h) against every shadow
// shell drawn whole with its hair test: the shadows they cast on the floor,
// the walls and the other tribbles look the same.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/image_compare.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

constexpr int kWidth = 320, kHeight = 180;

// Three tribbles on the floor seen from close above, their shadows beside
// them: large in the map, so the outer shell's hair reaches into it.
FrameView crowd(RenderHarness& h, glm::vec3 light) {
    FrameView v = h.view({0.0f, 1.7f, 1.4f}, {0.0f, 0.0f, 0.0f}, light);
    const glm::vec3 colors[] = {{0.32f, 0.15f, 0.06f}, {0.6f, 0.55f, 0.5f}, {0.2f, 0.12f, 0.08f}};
    for (int i = 0; i < 3; ++i)
        v.bodies.push_back(tribble({-0.6f + 0.6f * float(i), 0.35f, (i % 2 ? 0.25f : -0.2f)}, 0.35f, colors[i], std::uint32_t(i + 1)));
    return v;
}

Image render_with(std::initializer_list<const char*> assignments, glm::vec3 light) {
    RenderHarness h(kWidth, kHeight, assignments);
    EXPECT_TRUE(h.ok()) << h.error();
    return h.ok() ? h.render(crowd(h, light)) : Image{};
}

} // namespace

TEST(FurShadowCaster, SolidCoatAndRimsCastTheShellsShadow) {
    // From high to low: the coat's edge at every angle.
    for (glm::vec3 light : {glm::vec3(0.2f, 1.0f, 0.1f), glm::vec3(0.7f, 0.6f, 0.3f), glm::vec3(-0.9f, 0.35f, 0.2f)}) {
        light = glm::normalize(light);
        const Image shells = render_with({"fur.shadow_solid=0"}, light);
        const double coat = compare_images(shells, render_with({"fur.shadow_solid=0.7"}, light), 8).psnr_db;
        const double rims =
            compare_images(shells, render_with({"fur.shadow_solid=0.7", "fur.shadow_rims=1"}, light), 8).psnr_db;
        // The yardstick: the whole coat solid to the tips casts a visibly
        // different shadow (its hair's edge gone).
        const double tips = compare_images(shells, render_with({"fur.shadow_solid=1"}, light), 8).psnr_db;
        std::printf("light %.2f,%.2f,%.2f: PSNR against whole shells: solid coat %.1f dB, with rims %.1f, "
                    "solid to the tips %.1f\n",
                    light.x, light.y, light.z, coat, rims, tips);
        EXPECT_GT(coat, 45.0) << "light " << light.x << "," << light.y << "," << light.z;
        EXPECT_GT(rims, 45.0) << "light " << light.x << "," << light.y << "," << light.z;
        EXPECT_LT(tips, 35.0) << "test setup: the fur's shadow must show in the frame";
    }
}
