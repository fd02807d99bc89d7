// Fur in close-up, rendered in-process: golden images of a tribble at rest,
// moving fast, and at beat 0 and 1, plus checks that what the fur should do
// is visible in the pixels.
#include <gtest/gtest.h>

#include "core/image_compare.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

const glm::vec3 kFurColor(0.32f, 0.15f, 0.06f);
const glm::vec3 kLight(0.5f, 0.8f, 0.35f);

FrameView close_up(RenderHarness& h, const BodyInstance& b) {
    FrameView v = h.view(b.position + glm::vec3(0.0f, 0.3f, 0.95f), b.position, kLight);
    v.bodies.push_back(b);
    return v;
}

double psnr(const Image& a, const Image& b) { return compare_images(a, b, 8).psnr_db; }

} // namespace

class FurRender : public ::testing::Test {
protected:
    static void SetUpTestSuite() { harness = new RenderHarness(640, 480, {"fur.lod=0"}); }
    static void TearDownTestSuite() { delete harness; }
    static RenderHarness* harness;
    void SetUp() override { ASSERT_TRUE(harness->ok()) << harness->error(); }
};
RenderHarness* FurRender::harness = nullptr;

TEST_F(FurRender, AtRest) {
    const Image img = harness->render(close_up(*harness, tribble({0, 0.35f, 0}, 0.35f, kFurColor)));
    std::string msg;
    EXPECT_TRUE(matches_golden(img, "fur_rest", &msg)) << msg;
}

TEST_F(FurRender, MovingFastBendsBackwards) {
    BodyInstance b = tribble({0, 0.35f, 0}, 0.35f, kFurColor);
    b.velocity_mean = glm::vec3(6.0f, 0, 0); // moving right: the fur streams left
    const Image img = harness->render(close_up(*harness, b));
    std::string msg;
    EXPECT_TRUE(matches_golden(img, "fur_fast", &msg)) << msg;
}

TEST_F(FurRender, BeatZeroAndOne) {
    FrameView v = close_up(*harness, tribble({0, 0.35f, 0}, 0.35f, kFurColor));
    v.time = 10.3;
    v.beat = 0.0f;
    const Image still = harness->render(v);
    v.beat = 1.0f;
    const Image beat = harness->render(v);
    std::string msg;
    EXPECT_TRUE(matches_golden(still, "fur_beat0", &msg)) << msg;
    EXPECT_TRUE(matches_golden(beat, "fur_beat1", &msg)) << msg;
    EXPECT_LT(psnr(still, beat), 35.0) << "the beat should visibly move the hair";
}
