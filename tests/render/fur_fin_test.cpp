// Fins in a close-up (render/fin_pass.h): they add hair at the silhouette
// and nowhere else. Pixels outside the shells' own coverage, and deep inside
// it, are the same with and without fins; most pixels of the fringe of fur
// just inside its edge change.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <vector>

#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

constexpr int kWidth = 320, kHeight = 240;

// Chessboard distance of every pixel to the nearest pixel whose mark
// equals `to` (a breadth-first flood from all of them).
std::vector<int> distance_to(const std::vector<std::uint8_t>& marks, std::uint8_t to) {
    std::vector<int> d(marks.size(), 1 << 20);
    std::deque<int> queue;
    for (int i = 0; i < int(marks.size()); ++i)
        if ((marks[std::size_t(i)] != 0) == (to != 0)) d[std::size_t(i)] = 0, queue.push_back(i);
    while (!queue.empty()) {
        const int i = queue.front();
        queue.pop_front();
        const int x = i % kWidth, y = i / kWidth;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= kWidth || ny >= kHeight) continue;
                const std::size_t j = std::size_t(ny * kWidth + nx);
                if (d[j] > d[std::size_t(i)] + 1) d[j] = d[std::size_t(i)] + 1, queue.push_back(int(j));
            }
    }
    return d;
}

bool differs(const Image& a, const Image& b, std::size_t i, int by) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c])) > by) return true;
    return false;
}

} // namespace

TEST(FurFins, AddHairOnlyNearTheSilhouette) {
    const BodyInstance b = tribble({0, 0.35f, 0}, 0.35f, glm::vec3(0.32f, 0.15f, 0.06f));
    std::vector<std::uint8_t> shells;
    auto render = [&](const char* fins) {
        RenderHarness h(kWidth, kHeight, {"fur.lod=0", "fur.shells=4", "fur.march=0", fins});
        EXPECT_TRUE(h.ok()) << h.error();
        if (!h.ok()) return Image(kWidth, kHeight);
        FrameView v = h.view(b.position + glm::vec3(0.0f, 0.3f, 0.95f), b.position, glm::vec3(0.5f, 0.8f, 0.35f));
        v.bodies.push_back(b);
        const Image img = h.render(v);
        if (shells.empty()) shells = h.coverage();
        return img;
    };
    const Image without = render("fur.fins=0");
    const Image with = render("fur.fins=1");
    ASSERT_EQ(shells.size(), std::size_t(kWidth * kHeight));
    const std::vector<int> outside = distance_to(shells, 1), inside = distance_to(shells, 0);
    // The shells' coverage reaches out to their faintest tips; the fins end
    // where the shells do, and stand within ~20 degrees of the silhouette.
    // Four shells, so a fin drawn inside would show through them.
    const int kReach = 4, kFringe = 8, kDeep = 30;
    int far_changed = 0, deep_changed = 0, deep = 0, near_changed = 0, near = 0;
    for (std::size_t i = 0; i < shells.size(); ++i) {
        const bool changed = differs(with, without, i, 2);
        if (outside[i] > kReach) far_changed += changed;
        else if (inside[i] > kDeep) deep += 1, deep_changed += changed;
        else if (inside[i] > 0 && inside[i] <= kFringe) near += 1, near_changed += differs(with, without, i, 8);
    }
    std::printf("fins: %d of %d pixels in the shells' fringe changed; far outside %d, %d of %d deep inside\n",
                near_changed, near, far_changed, deep_changed, deep);
    EXPECT_EQ(far_changed, 0) << "fins drew far outside the silhouette";
    EXPECT_GT(deep, 1000);
    EXPECT_EQ(deep_changed, 0) << "fins drew inside the tribble, away from its silhouette";
    EXPECT_GT(near_changed, near / 4) << "fins should add hair in the fringe";
}
