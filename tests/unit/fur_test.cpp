// Fur logic without GL: the bend takes any input and stays finite and capped,
// shells stay nested and never turn inside out, LOD follows projected size,
// and the hair layout is the same on every start and seamless across faces.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/finite.h"
#include "core/rng.h"
#include "fur/fur_bend.h"
#include "fur/fur_lod.h"
#include "fur/hair_layout.h"
#include "scene/mesh_data.h"

using namespace tribbles;

namespace {

const glm::vec3 kGravity(0, -9.81f, 0);
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

glm::quat random_orientation(Rng& rng) {
    return glm::normalize(glm::quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
}

// Shell point the way shaders/fur.vert builds it: core + h * depth along n, plus the offset.
glm::vec3 shell_point(const glm::vec3& n, float h, const glm::vec3& bend, float beat, float t) {
    const float core = 0.7f, depth = 0.34f;
    return n * (core + depth * h) + shell_offset(n, h, bend, beat, t, FurBendParams{}) * depth;
}

} // namespace

TEST(FurBend, RestingTribbleSagsWithGravity) {
    const glm::vec3 b = fur_bend(kGravity, glm::vec3(0), glm::quat(1, 0, 0, 0), FurBendParams{});
    EXPECT_NEAR(b.x, 0, 1e-6f);
    EXPECT_LT(b.y, -0.2f); // toward the floor
    EXPECT_NEAR(b.z, 0, 1e-6f);
}

TEST(FurBend, GravityIsCarriedIntoModelSpace) {
    // A tribble rolled upside down (180 degrees about x) sees gravity along +y of its model.
    const glm::quat upside_down = glm::angleAxis(float(M_PI), glm::vec3(1, 0, 0));
    const glm::vec3 b = fur_bend(kGravity, glm::vec3(0), upside_down, FurBendParams{});
    EXPECT_GT(b.y, 0.2f);
}

TEST(FurBend, BendsAgainstMotionAndMoreWhenFaster) {
    FurBendParams p;
    p.gravity_sag = 0;
    const glm::vec3 slow = fur_bend(kGravity, glm::vec3(1, 0, 0), glm::quat(1, 0, 0, 0), p);
    const glm::vec3 fast = fur_bend(kGravity, glm::vec3(8, 0, 0), glm::quat(1, 0, 0, 0), p);
    EXPECT_LT(slow.x, 0.0f);
    EXPECT_LT(fast.x, slow.x);
}

TEST(FurBend, AnyInputGivesAFiniteCappedBend) {
    const FurBendParams p;
    Rng rng(3);
    const glm::vec3 velocities[] = {glm::vec3(0), glm::vec3(1000, 0, 0), glm::vec3(-1e30f, 1e30f, 0),
                                    glm::vec3(kNaN, 0, 0), glm::vec3(kInf, -kInf, 0), glm::vec3(1e-30f)};
    for (const glm::vec3& v : velocities)
        for (int i = 0; i < 50; ++i) {
            const glm::vec3 b = fur_bend(kGravity, v, random_orientation(rng), p);
            ASSERT_TRUE(finite(b));
            ASSERT_LE(glm::length(b), p.max_bend + 1e-5f);
        }
    EXPECT_TRUE(finite(fur_bend(glm::vec3(kNaN), glm::vec3(0), glm::quat(0, 0, 0, 0), p)));
    EXPECT_TRUE(finite(fur_bend(glm::vec3(1e30f), glm::vec3(0), glm::quat(kNaN, 0, 0, 0), p)));
}

TEST(FurBend, ThousandMetresPerSecondLaysTheFurBackButNoFurther) {
    FurBendParams p;
    p.gravity_sag = 0;
    const glm::vec3 b = fur_bend(kGravity, glm::vec3(0, 0, 1000), glm::quat(1, 0, 0, 0), p);
    EXPECT_NEAR(b.z, -p.motion_bend, 1e-4f);
}

TEST(FurShells, StayNestedAndNeverTurnInsideOut) {
    // For random bends up to the cap, beats 0..1 and times, every direction's
    // shell point moves outward with h, and every triangle of every displaced
    // shell still faces outward.
    const MeshData sphere = make_cube_sphere(10);
    Rng rng(11);
    for (int trial = 0; trial < 40; ++trial) {
        glm::vec3 bend(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        bend = glm::normalize(bend) * rng.uniform(0, FurBendParams{}.max_bend);
        const float beat = rng.uniform(), time = rng.uniform(0, 1e4f);
        for (const Vertex& v : sphere.vertices) {
            float last = 0;
            for (int s = 0; s <= 16; ++s) {
                const float r = glm::length(shell_point(v.normal, s / 16.0f, bend, beat, time));
                ASSERT_GT(r, last) << "shells crossed at trial " << trial;
                last = r;
            }
        }
        for (float h : {0.25f, 0.5f, 1.0f})
            for (std::size_t i = 0; i < sphere.indices.size(); i += 3) {
                const glm::vec3 n[3] = {sphere.vertices[sphere.indices[i]].normal, sphere.vertices[sphere.indices[i + 1]].normal,
                                        sphere.vertices[sphere.indices[i + 2]].normal};
                const glm::vec3 a = shell_point(n[0], h, bend, beat, time), b = shell_point(n[1], h, bend, beat, time),
                                c = shell_point(n[2], h, bend, beat, time);
                ASSERT_GT(glm::dot(glm::cross(b - a, c - a), n[0] + n[1] + n[2]), 0.0f)
                    << "a shell turned inside out at trial " << trial << ", h " << h;
            }
    }
}

TEST(FurShells, OffsetIsFiniteForAnyInput) {
    const FurBendParams p;
    for (float h : {kNaN, -1.0f, 0.0f, 0.5f, 1.0f, 7.0f, kInf})
        for (float beat : {kNaN, -3.0f, 0.0f, 1.0f, 1e9f})
            for (float t : {0.0f, 3600.0f * 24, kNaN, 1e30f}) {
                const glm::vec3 o = shell_offset(glm::vec3(0, 1, 0), h, glm::vec3(kNaN, 1e30f, 0), beat, t, p);
                ASSERT_TRUE(finite(o));
                ASSERT_LE(glm::length(o), p.max_bend + p.tremble + kMaxInwardBend);
            }
}

TEST(FurShells, BeatMakesTheTipsTremble) {
    const FurBendParams p;
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f));
    const glm::vec3 still = shell_offset(n, 1.0f, glm::vec3(0), 0.0f, 1.0f, p);
    const glm::vec3 a = shell_offset(n, 1.0f, glm::vec3(0), 1.0f, 1.0f, p);
    const glm::vec3 b = shell_offset(n, 1.0f, glm::vec3(0), 1.0f, 1.05f, p);
    EXPECT_EQ(still, glm::vec3(0));
    EXPECT_GT(glm::distance(a, b), 0.01f); // it moves over time at beat 1
    EXPECT_EQ(shell_offset(n, 0.0f, glm::vec3(0), 1.0f, 1.0f, p), glm::vec3(0)); // roots stay put
}

TEST(FurLod, FollowsProjectedSize) {
    FurLodParams p;
    p.max_shells = 32;
    p.min_shells = 3; // a low floor and 1 shell per pixel, so the far count is the curve's
    p.shells_per_pixel = 1;
    const float depth = 0.12f, focal = 600;
    const float near = fur_shell_count(depth, 1.0f, focal, p), far = fur_shell_count(depth, 20.0f, focal, p);
    EXPECT_EQ(near, 32.0f);
    EXPECT_LT(far, 5.0f);
    EXPECT_GE(far, p.min_shells);
    // Continuous: no jump between nearby distances.
    for (float d = 1.0f; d < 30.0f; d += 0.01f)
        ASSERT_LT(std::fabs(fur_shell_count(depth, d, focal, p) - fur_shell_count(depth, d + 0.01f, focal, p)), 0.5f);
}

TEST(FurLod, OffMeansTheFullCount) {
    FurLodParams p;
    p.enabled = false;
    p.max_shells = 128;
    EXPECT_EQ(fur_shell_count(0.12f, 100.0f, 600, p), 128.0f);
}

TEST(FurLod, BadInputGivesTheFullCount) {
    FurLodParams p;
    for (float d : {0.0f, -1.0f, kNaN}) EXPECT_EQ(fur_shell_count(0.12f, d, 600, p), p.max_shells) << d;
    EXPECT_EQ(fur_shell_count(0.12f, kInf, 600, p), p.min_shells); // infinitely far: the fewest
    EXPECT_EQ(fur_shell_count(0.12f, 2.0f, kNaN, p), p.max_shells);
}

TEST(FurLod, PartialShellsFadeInWithoutPopping) {
    EXPECT_EQ(shell_instances(10.0f), 10);
    EXPECT_EQ(shell_instances(10.25f), 11);
    EXPECT_FLOAT_EQ(shell_fade(10, 10.25f), 0.25f);
    EXPECT_FLOAT_EQ(shell_fade(9, 10.25f), 1.0f);
    EXPECT_FLOAT_EQ(shell_height(9, 10.0f), 1.0f);
    // As the count grows past 10, shell 11 slides in from beyond the tips.
    EXPECT_GT(shell_height(10, 10.01f), 1.0f);
    EXPECT_NEAR(shell_height(10, 11.0f), 1.0f, 1e-6f);
}

TEST(FurLod, CompensatedAlphaKeepsStackedOpacity) {
    const float a = 0.2f, ref = 32;
    for (float n : {4.0f, 8.0f, 17.5f, 32.0f, 128.0f}) {
        const float per_shell = compensated_alpha(a, n, ref);
        EXPECT_NEAR(1 - std::pow(1 - per_shell, n), 1 - std::pow(1 - a, ref), 1e-4f) << n;
    }
}

TEST(HairLayout, IsTheSameOnEveryStart) {
    HairLayoutDesc d;
    d.size = 64;
    const HairLayout a = generate_hair_layout(d), b = generate_hair_layout(d);
    EXPECT_EQ(a.texels, b.texels);
    d.seed += 1;
    EXPECT_NE(generate_hair_layout(d).texels, a.texels);
}

TEST(HairLayout, CoversTheSphereEvenly) {
    HairLayoutDesc d;
    d.size = 96;
    const HairLayout h = generate_hair_layout(d);
    EXPECT_GT(h.coverage, 0.4);
    EXPECT_LT(h.coverage, 0.95);
    // Each face (including the cube corners, where a naive cube map crowds
    // texels) is covered about as much as the whole.
    for (int face = 0; face < 6; ++face) {
        std::size_t covered = 0;
        for (int i = 0; i < d.size * d.size; ++i) covered += h.texels[(std::size_t(face) * d.size * d.size + i) * 4] > 0;
        EXPECT_NEAR(double(covered) / (d.size * d.size), h.coverage, 0.05) << "face " << face;
    }
}

TEST(HairLayout, HairsContinueAcrossCubeEdges) {
    // The +x face's last column (s = 1) borders the -z face's first column
    // (s = 0) at the same row. If hairs continue across the edge, texels on the
    // two sides differ no more than neighbouring texels inside one face; a
    // layout made per face would differ like unrelated texels.
    HairLayoutDesc d;
    d.size = 128;
    d.root_radius = 0.03f;        // hairs a few texels wide, so neighbours correlate
    d.hairs_per_steradian = 400;
    const HairLayout h = generate_hair_layout(d);
    auto height = [&](int face, int x, int y) {
        return h.texels[((std::size_t(face) * d.size + y) * d.size + x) * 4] / 65535.0;
    };
    const int last = d.size - 1;
    double across = 0, within = 0, unrelated = 0;
    for (int y = 0; y < d.size; ++y) {
        across += std::fabs(height(0, last, y) - height(5, 0, y));
        within += std::fabs(height(0, last, y) - height(0, last - 1, y));
        unrelated += std::fabs(height(0, last, y) - height(5, 0, (y + d.size / 2) % d.size));
    }
    EXPECT_LT(across, 1.3 * within);
    EXPECT_LT(across, 0.7 * unrelated);
}
