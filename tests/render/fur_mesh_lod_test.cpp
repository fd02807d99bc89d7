// Shell tessellation by screen size (fur.mesh_error_px) drawn for real: a
// far crowd sends far fewer triangles through the pipeline while its image
// stays within the stated error of the finest meshes' image.
#include <gtest/gtest.h>

#include <string>

#include "bench/region_error.h"
#include "core/ssim.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

struct Shot {
    Image image;
    std::vector<std::uint8_t> coverage;
    GLuint primitives = 0; // primitives the frame's draws sent (all passes)
};

// One near tribble and a far crowd, at the given mesh error.
Shot crowd(const std::string& mesh_error) {
    const std::string set = "fur.mesh_error_px=" + mesh_error;
    RenderHarness h(320, 240, {"fur.lod=0", "fur.march=0", set.c_str()}); // the shell meshes
    EXPECT_TRUE(h.ok()) << h.error();
    FrameView v = h.view(glm::vec3(0.0f, 0.6f, 2.0f), glm::vec3(0.0f, 0.3f, -4.0f), glm::vec3(0.5f, 0.8f, 0.35f));
    v.bodies.push_back(tribble(glm::vec3(-0.35f, 0.2f, 1.0f), 0.2f, glm::vec3(0.32f, 0.15f, 0.06f), 1));
    for (int i = 0; i < 12; ++i)
        v.bodies.push_back(tribble(glm::vec3(-2.2f + 0.4f * float(i), 0.15f, -5.0f - 0.3f * float(i % 3)), 0.15f,
                                   glm::vec3(0.5f, 0.35f, 0.15f), std::uint32_t(i + 2)));
    Shot s;
    GLuint query = 0;
    glGenQueries(1, &query);
    glBeginQuery(GL_PRIMITIVES_GENERATED, query);
    s.image = h.render(v);
    glEndQuery(GL_PRIMITIVES_GENERATED);
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &s.primitives);
    glDeleteQueries(1, &query);
    s.coverage = h.coverage();
    return s;
}

} // namespace

TEST(FurMeshLod, FarCrowdSendsFewerTrianglesAtTheSameImage) {
    const Shot finest = crowd("0"), lod = crowd("0.5");
    ASSERT_GT(finest.primitives, 0u);
    // The 12 far tribbles (a few pixels across) drop from 10 to 2-4 quads
    // per cube edge; the near one keeps 10.
    EXPECT_LT(double(lod.primitives), 0.6 * double(finest.primitives))
        << finest.primitives << " -> " << lod.primitives;
    PixelMask covered{320, 240, finest.coverage};
    const FrameError e = frame_error(finest.image, lod.image, dilate(covered, 2),
                                     PixelMask{320, 240, std::vector<std::uint8_t>(covered.on.size(), 0)});
    EXPECT_GT(e.fur.pixels, 500);
    EXPECT_GE(e.fur.ssim, 0.99) << "fur-region SSIM against the finest meshes";
    EXPECT_GE(e.psnr, 40.0);
}
