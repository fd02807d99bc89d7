#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "core/closed_bspline.h"

using namespace tribbles;

namespace {
ClosedBSpline loop() {
    return ClosedBSpline({{-4, 1, -4}, {4, 2, -4}, {5, 1, 3}, {0, 3, 5}, {-5, 1.5f, 2}});
}
} // namespace

TEST(ClosedBSpline, LoopMeetsItself) {
    const ClosedBSpline s = loop();
    EXPECT_LT(glm::distance(s.position(0), s.position(s.segments())), 1e-5f);
    EXPECT_LT(glm::distance(s.derivative(0), s.derivative(s.segments())), 1e-5f);
}

TEST(ClosedBSpline, IsC2AtEveryJoint) {
    const ClosedBSpline s = loop();
    const double e = 1e-7;
    for (int i = 0; i < s.segments(); ++i) {
        EXPECT_LT(glm::distance(s.position(i - e), s.position(i + e)), 1e-4f) << i;
        EXPECT_LT(glm::distance(s.derivative(i - e), s.derivative(i + e)), 1e-4f) << i;
        EXPECT_LT(glm::distance(s.second_derivative(i - e), s.second_derivative(i + e)), 1e-3f) << i;
    }
}

TEST(ClosedBSpline, DerivativesMatchFiniteDifferences) {
    const ClosedBSpline s = loop();
    const double h = 1e-4;
    for (double u = 0.05; u < s.segments(); u += 0.37) {
        const glm::vec3 d = (s.position(u + h) - s.position(u - h)) / float(2 * h);
        EXPECT_LT(glm::distance(d, s.derivative(u)), 2e-2f) << u;
        const glm::vec3 dd = (s.derivative(u + h) - s.derivative(u - h)) / float(2 * h);
        EXPECT_LT(glm::distance(dd, s.second_derivative(u)), 2e-2f) << u;
    }
}

TEST(ClosedBSpline, ArcLengthGivesConstantSpeed) {
    const ClosedBSpline s = loop();
    const int steps = 2000;
    const double ds = s.length() / steps;
    for (int i = 0; i < steps; ++i) {
        const double moved = glm::distance(s.position_at_distance(i * ds), s.position_at_distance((i + 1) * ds));
        ASSERT_NEAR(moved / ds, 1.0, 0.01) << "step " << i;
    }
}

TEST(ClosedBSpline, WrapsAnyParameter) {
    const ClosedBSpline s = loop();
    EXPECT_LT(glm::distance(s.position(-0.25), s.position(s.segments() - 0.25)), 1e-4f);
    EXPECT_LT(glm::distance(s.position_at_distance(-1.0), s.position_at_distance(s.length() - 1.0)), 1e-3f);
    const glm::vec3 far = s.position_at_distance(1e12);
    EXPECT_TRUE(std::isfinite(far.x) && std::isfinite(far.y) && std::isfinite(far.z));
    const glm::vec3 bogus = s.position(NAN);
    EXPECT_TRUE(std::isfinite(bogus.x));
}

TEST(ClosedBSpline, NeedsFourPoints) {
    EXPECT_THROW(ClosedBSpline({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), std::invalid_argument);
}
