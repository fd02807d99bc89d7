// render.core_coat: cores inside the fur's solid shadow coat are drawn
// without direct light (render/core_coat.h). The rule says when the coat is
// cast for every tribble; the renders show that where it is, the frame is
// the one the cores' lookup gives, and where it is not, the cores keep it.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/image_compare.h"
#include "demo/tunables.h"
#include "render/core_coat.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

constexpr int kWidth = 320, kHeight = 180;

Tunables preset(Quality q) {
    Settings s;
    s.apply_quality(q);
    return s.values();
}

// Three tribbles on the floor from close above, lit from three sides.
FrameView crowd(RenderHarness& h, glm::vec3 light) {
    FrameView v = h.view({0.0f, 1.5f, 1.6f}, {0.0f, 0.2f, 0.0f}, light);
    const glm::vec3 colors[] = {{0.32f, 0.15f, 0.06f}, {0.6f, 0.55f, 0.5f}, {0.2f, 0.12f, 0.08f}};
    for (int i = 0; i < 3; ++i)
        v.bodies.push_back(tribble({-0.6f + 0.6f * float(i), 0.35f, (i % 2 ? 0.25f : -0.2f)}, 0.35f, colors[i],
                                   std::uint32_t(i + 1)));
    return v;
}

Image render_with(std::initializer_list<const char*> assignments, glm::vec3 light) {
    RenderHarness h(kWidth, kHeight, assignments);
    EXPECT_TRUE(h.ok()) << h.error();
    return h.ok() ? h.render(crowd(h, light)) : Image{};
}

const glm::vec3 kLights[] = {{0.2f, 1.0f, 0.1f}, {0.7f, 0.6f, 0.3f}, {-0.9f, 0.45f, 0.2f}};

} // namespace

TEST(CoreCoat, RuleFollowsTheShadowShells) {
    for (Quality q : {Quality::Low, Quality::Medium, Quality::High}) {
        const Tunables t = preset(q);
        EXPECT_TRUE(fur_coat_shadows_cores(t.fur, t.shadow)) << "preset " << int(q);
    }
    const Tunables reference = preset(Quality::Reference); // every shell tests its hair: no coat
    EXPECT_FALSE(fur_coat_shadows_cores(reference.fur, reference.shadow));
    Tunables t = preset(Quality::High);
    t.fur.shadow_shells = 1; // one shadow shell at the tips: floor(0.7 * 1) = 0, no coat shell
    EXPECT_FALSE(fur_coat_shadows_cores(t.fur, t.shadow));
    t = preset(Quality::High);
    t.fur.lod_min_shells = 1; // a far tribble may get one shell
    EXPECT_FALSE(fur_coat_shadows_cores(t.fur, t.shadow));
    t = preset(Quality::High);
    t.fur.shadow_solid = 0.3f; // 0.3 * 3 shells < 1: no shell at or under it
    EXPECT_FALSE(fur_coat_shadows_cores(t.fur, t.shadow));
    t = preset(Quality::High);
    t.fur.enabled = false;
    EXPECT_FALSE(fur_coat_shadows_cores(t.fur, t.shadow));
    t = preset(Quality::High);
    t.shadow.enabled = false;
    EXPECT_FALSE(fur_coat_shadows_cores(t.fur, t.shadow));
}

TEST(CoreCoat, CoresUnderTheCoatLookAsWithTheirLookup) {
    struct Shadow {
        const char *shells, *size, *pcf;
    };
    // high's shadow shells and map, and low's
    const Shadow shadows[] = {{"fur.shadow_shells=3", "shadow.size=2048", "shadow.pcf=3"},
                              {"fur.shadow_shells=2", "shadow.size=512", "shadow.pcf=1"}};
    for (glm::vec3 light : kLights) {
        light = glm::normalize(light);
        for (const Shadow& m : shadows) {
            const Image lit = render_with({m.shells, m.size, m.pcf, "render.core_coat=0"}, light);
            const Image coat = render_with({m.shells, m.size, m.pcf, "render.core_coat=1"}, light);
            const double psnr = compare_images(lit, coat, 8).psnr_db;
            std::printf("%s %s light %.2f,%.2f,%.2f: core coat against the cores' lookup %.1f dB\n", m.shells, m.size,
                        light.x, light.y, light.z, psnr);
            EXPECT_GT(psnr, 90.0) << m.shells << " light " << light.x << "," << light.y << "," << light.z;
        }
    }
}

TEST(CoreCoat, CoresWithoutACoatKeepTheirLight) {
    // One shadow shell casts no coat: the rule keeps the cores' light, so the
    // frame is the same; dropping it there shows (the cores' lit sides).
    for (glm::vec3 light : kLights) {
        light = glm::normalize(light);
        const Image lit = render_with({"fur.shadow_shells=1", "render.core_coat=0"}, light);
        const Image kept = render_with({"fur.shadow_shells=1", "render.core_coat=1"}, light);
        EXPECT_GT(compare_images(lit, kept, 8).psnr_db, 90.0);
    }
}

TEST(CoreCoat, BareCoresStillCastTheirShadow) {
    // Without fur nothing hides a core from the light, so its own depth
    // must reach the map: under a light from nearly straight above the
    // walls cast nothing into view, and the floor shows the cores' shadows.
    const glm::vec3 light = glm::normalize(glm::vec3(0.05f, 1.0f, 0.02f));
    const Image cast = render_with({"fur.enabled=0"}, light);
    const Image unshadowed = render_with({"fur.enabled=0", "shadow.enabled=0"}, light);
    const double psnr = compare_images(cast, unshadowed, 8).psnr_db;
    std::printf("bare cores, shadows on against off: %.1f dB\n", psnr);
    EXPECT_LT(psnr, 35.0) << "the cores' shadows are missing";
}
