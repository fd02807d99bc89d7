// fur.vertex_light: the shells' light that is smooth across them is
// evaluated per vertex and interpolated (shaders/fur_light.glsl). Up close,
// where a shell's vertices lie furthest apart on screen and Kajiya-Kay's
// narrow specular lobe crosses the ball, the image must stay that of the
// light evaluated at every fragment.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/image_compare.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

Image close_up(const char* vertex_light, glm::vec3 light) {
    RenderHarness h(320, 240, {"fur.lod=0", vertex_light});
    EXPECT_TRUE(h.ok()) << h.error();
    if (!h.ok()) return Image(320, 240);
    const BodyInstance b = tribble({0, 0.35f, 0}, 0.35f, glm::vec3(0.55f, 0.42f, 0.30f));
    FrameView v = h.view(b.position + glm::vec3(0.0f, 0.25f, 0.8f), b.position, light);
    v.bodies.push_back(b);
    return h.render(v);
}

} // namespace

TEST(FurVertexLight, LooksLikeTheLightOfEveryFragment) {
    // A high sun, a low one from the side and one from behind (the rim).
    for (const glm::vec3 light : {glm::vec3(0.5f, 0.8f, 0.35f), glm::vec3(-0.9f, 0.25f, 0.2f), glm::vec3(0.1f, 0.4f, -0.9f)}) {
        const Image every_fragment = close_up("fur.vertex_light=0", glm::normalize(light));
        const Image per_vertex = close_up("fur.vertex_light=1", glm::normalize(light));
        const ImageDifference d = compare_images(every_fragment, per_vertex, 8);
        std::printf("light (%.2f %.2f %.2f): PSNR %.1f dB, %.3f%% of pixels off by more than 8\n", light.x, light.y,
                    light.z, d.psnr_db, 100 * d.fraction_off);
        // 60-63 dB measured; interpolating sin^2(t, hv) instead of the
        // cosine (the lobe's peak lost between vertices) gave 53.8.
        EXPECT_GT(d.psnr_db, 57.0);
        EXPECT_EQ(d.fraction_off, 0.0);
    }
}
