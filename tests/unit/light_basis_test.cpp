// The shadow camera's basis: orthonormal and finite for every input, the
// identity at the zenith and continuous through it (a fixed-up look-at
// degenerates exactly there).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "core/rng.h"
#include "light/light_basis.h"

using namespace tribbles;

namespace {

void expect_orthonormal(const LightBasis& b, const glm::vec3& input) {
    for (const glm::vec3& v : {b.right, b.up, b.toward}) {
        ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))
            << input.x << " " << input.y << " " << input.z;
        ASSERT_NEAR(glm::length(v), 1.0f, 1e-5f);
    }
    ASSERT_NEAR(glm::dot(b.right, b.up), 0.0f, 1e-5f);
    ASSERT_NEAR(glm::dot(b.right, b.toward), 0.0f, 1e-5f);
    ASSERT_NEAR(glm::dot(b.up, b.toward), 0.0f, 1e-5f);
    ASSERT_LT(glm::distance(glm::cross(b.right, b.up), b.toward), 1e-5f) << "not right-handed";
}

} // namespace

TEST(LightBasis, NeverNaNAndAlwaysOrthonormal) {
    Rng rng(5);
    for (int i = 0; i < 100000; ++i) {
        const glm::vec3 d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        const LightBasis b = light_basis(d);
        expect_orthonormal(b, d);
        if (glm::length(d) > 1e-3f) {
            ASSERT_LT(glm::distance(b.toward, glm::normalize(d)), 1e-5f);
        }
    }
    const glm::vec3 special[] = {{0, 1, 0},     {0, -1, 0},        {0, 0, 0},           {1e-30f, 1, 0},
                                 {1e-30f, -1, 0}, {0, 1e-30f, 0},  {NAN, 1, 0},          {INFINITY, 0, 0},
                                 {1e30f, 1e30f, 1e30f}, {0, 1, 1e-8f}, {0, -1, 1e-7f}, {1, 0, 0}};
    for (const glm::vec3& d : special) expect_orthonormal(light_basis(d), d);
}

TEST(LightBasis, ZenithIsTheIdentity) {
    const LightBasis b = light_basis({0, 1, 0});
    EXPECT_LT(glm::distance(b.right, glm::vec3(1, 0, 0)), 1e-6f);
    EXPECT_LT(glm::distance(b.up, glm::vec3(0, 0, -1)), 1e-6f);
    EXPECT_LT(glm::distance(b.toward, glm::vec3(0, 1, 0)), 1e-6f);
}

TEST(LightBasis, ContinuousThroughTheZenith) {
    const LightBasis z = light_basis({0, 1, 0});
    for (float tilt : {1e-6f, 1e-4f, 1e-2f})
        for (int k = 0; k < 64; ++k) {
            const float a = 6.2831853f * k / 64;
            const glm::vec3 d(std::sin(tilt) * std::cos(a), std::cos(tilt), std::sin(tilt) * std::sin(a));
            const LightBasis b = light_basis(d);
            // The minimal rotation moves every axis by at most the tilt.
            EXPECT_LT(glm::distance(b.right, z.right), 2 * tilt + 1e-6f) << tilt << " " << a;
            EXPECT_LT(glm::distance(b.up, z.up), 2 * tilt + 1e-6f) << tilt << " " << a;
        }
}

TEST(LightBasis, ViewMatrixLooksDownTheLight) {
    Rng rng(8);
    for (int i = 0; i < 1000; ++i) {
        const glm::vec3 d = glm::normalize(glm::vec3(rng.uniform(-1, 1), rng.uniform(0.01f, 1), rng.uniform(-1, 1)));
        const glm::mat4 v = light_view_matrix(light_basis(d));
        EXPECT_LT(glm::distance(glm::vec3(v * glm::vec4(d, 0)), glm::vec3(0, 0, 1)), 1e-5f);
    }
}
