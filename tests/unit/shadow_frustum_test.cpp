// The fitted shadow frustum: everything the camera sees of the room and the
// bodies lies inside it, every caster that can shade a visible point is kept
// (and never cut by the near plane), casters that cannot are culled, the
// texel grid stays put while the camera moves, and no input breaks it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/frustum.h"
#include "core/rng.h"
#include "light/light_path.h"
#include "light/shadow_frustum.h"
#include "scene/room.h"

using namespace tribbles;

namespace {

struct Scene {
    Room room;
    Aabb bounds{};
    std::vector<Box> boxes;
    std::vector<glm::vec4> spheres;
    glm::mat4 camera{1};
    glm::vec3 light{0, 1, 0};
};

Scene random_scene(Rng& rng, int spheres) {
    Scene s;
    s.boxes = s.room.boxes();
    s.bounds = {glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    for (const Box& b : s.boxes) {
        s.bounds.min = glm::min(s.bounds.min, b.center - b.half_extents);
        s.bounds.max = glm::max(s.bounds.max, b.center + b.half_extents);
    }
    for (int i = 0; i < spheres; ++i) {
        const float r = rng.uniform(0.2f, 0.5f);
        s.spheres.push_back({rng.uniform(-5.5f, 5.5f), rng.uniform(r, 6.0f), rng.uniform(-5.5f, 5.5f), r});
    }
    // Cameras inside the room and outside it, looking anywhere (but not
    // exactly straight up or down).
    const glm::vec3 eye(rng.uniform(-9, 9), rng.uniform(0.2f, 7), rng.uniform(-9, 9));
    const float yaw = rng.uniform(0, 6.2832f), pitch = rng.uniform(-1.5f, 1.2f);
    const glm::vec3 fwd(std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw));
    s.camera = glm::perspective(glm::radians(rng.uniform(30, 90)), rng.uniform(0.5f, 2.5f), 0.05f, 100.0f) *
               glm::lookAt(eye, eye + fwd, glm::vec3(0, 1, 0));
    s.light = LightPath::from_angles(rng.uniform(0, 360), rng.uniform(1, 90)).direction;
    return s;
}

ShadowFrustum fit(const Scene& s, int map_size = 2048) {
    ShadowFitInput in;
    in.direction_to_light = s.light;
    in.camera_view_projection = s.camera;
    in.room = s.bounds;
    in.spheres = s.spheres.data();
    in.sphere_count = s.spheres.size();
    in.map_size = map_size;
    return fit_shadow_frustum(in);
}

bool in_clip(const glm::mat4& m, const glm::vec3& p, float eps) {
    const glm::vec4 c = m * glm::vec4(p, 1);
    return c.w > 0 && std::fabs(c.x) <= c.w * (1 + eps) && std::fabs(c.y) <= c.w * (1 + eps) &&
           std::fabs(c.z) <= c.w * (1 + eps);
}

glm::vec3 random_point_on_box(Rng& rng, const Box& b) {
    const int axis = int(rng.below(3));
    glm::vec3 p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    p[axis] = rng.uniform() < 0.5f ? -1.0f : 1.0f;
    return b.center + p * b.half_extents;
}

bool ray_hits_sphere(const glm::vec3& o, const glm::vec3& d, const glm::vec4& s) {
    const glm::vec3 oc = o - glm::vec3(s);
    const float b = glm::dot(oc, d), c = glm::dot(oc, oc) - s.w * s.w;
    const float disc = b * b - c;
    return disc >= 0 && -b + std::sqrt(disc) > 0;
}

} // namespace

TEST(ShadowFrustum, HoldsEveryVisibleReceiverAndNeverCutsACaster) {
    Rng rng(11);
    int scenes = 0, receivers = 0, shading_casters = 0;
    for (int n = 0; n < 400; ++n) {
        const Scene s = random_scene(rng, 12);
        const ShadowFrustum f = fit(s);
        bool any_visible = false;
        for (int i = 0; i < 400; ++i) {
            const glm::vec3 p = random_point_on_box(rng, s.boxes[rng.below(unsigned(s.boxes.size()))]);
            if (!in_clip(s.camera, p, 0)) continue;
            any_visible = true;
            ++receivers;
            ASSERT_FALSE(f.empty) << "scene " << n;
            ASSERT_TRUE(in_clip(f.view_projection, p, 1e-4f)) << "visible receiver outside the shadow frustum, scene " << n;
            // Every body between this point and the light must be kept.
            const Frustum planes = Frustum::from_matrix(f.view_projection);
            for (const glm::vec4& c : s.spheres)
                if (ray_hits_sphere(p, s.light, c)) {
                    ++shading_casters;
                    ASSERT_TRUE(planes.intersects_sphere(glm::vec3(c), c.w)) << "a caster that shades a visible point was culled";
                }
        }
        for (const glm::vec4& c : s.spheres) {
            // No caster reaches past the near plane (toward the light).
            const glm::vec3 top = glm::vec3(c) + s.light * c.w;
            const glm::vec4 clip = f.view_projection * glm::vec4(top, 1);
            if (!f.empty) {
                ASSERT_GE(clip.z, -1.0f - 1e-4f) << "a caster is cut by the near plane";
            }
            // A body the camera sees is a receiver too.
            if (!f.empty && in_clip(s.camera, glm::vec3(c), 0)) {
                ASSERT_TRUE(in_clip(f.view_projection, glm::vec3(c), 1e-4f));
            }
        }
        for (int i = 0; i < 8 && !f.empty; ++i) {
            const glm::vec3 corner(i & 1 ? s.bounds.max.x : s.bounds.min.x, i & 2 ? s.bounds.max.y : s.bounds.min.y,
                                   i & 4 ? s.bounds.max.z : s.bounds.min.z);
            ASSERT_GE((f.view_projection * glm::vec4(corner, 1)).z, -1.0f - 1e-4f) << "a wall is cut by the near plane";
        }
        scenes += any_visible;
    }
    EXPECT_GT(scenes, 100);
    EXPECT_GT(receivers, 10000);
    EXPECT_GT(shading_casters, 100);
}

TEST(ShadowFrustum, CullsCastersThatCannotShadeWhatIsSeen) {
    Scene s;
    s.bounds = {{-6.3f, -0.3f, -6.3f}, {6.3f, 2.0f, 6.3f}};
    // Looking down at the -x half from above; the light straight overhead.
    s.camera = glm::perspective(glm::radians(40.0f), 1.0f, 0.05f, 100.0f) *
               glm::lookAt(glm::vec3(-3, 8, 0), glm::vec3(-3, 0, 0), glm::vec3(0, 0, -1));
    s.light = {0, 1, 0};
    s.spheres = {{-3, 0.4f, 0, 0.4f}, {5, 0.4f, 5, 0.4f}, {-3, 5.0f, 0.5f, 0.3f}};
    const ShadowFrustum f = fit(s);
    ASSERT_FALSE(f.empty);
    const Frustum planes = Frustum::from_matrix(f.view_projection);
    EXPECT_TRUE(planes.intersects_sphere(glm::vec3(s.spheres[0]), s.spheres[0].w));
    EXPECT_FALSE(planes.intersects_sphere(glm::vec3(s.spheres[1]), s.spheres[1].w)) << "far corner body should be culled";
    EXPECT_TRUE(planes.intersects_sphere(glm::vec3(s.spheres[2]), s.spheres[2].w)) << "body in the air above the view casts";
    // The window covers what is seen (about 6 m across), not the whole room.
    EXPECT_LT(std::max(f.window_size.x, f.window_size.y), 9.0f);
}

TEST(ShadowFrustum, TexelGridStaysPutWhileTheCameraMoves) {
    Rng rng(21);
    Scene base = random_scene(rng, 0);
    base.light = LightPath::from_angles(35, 50).direction;
    int same_size = 0;
    for (int i = 0; i < 200; ++i) {
        const glm::vec3 eye(rng.uniform(-4, 4), rng.uniform(1.5f, 3), rng.uniform(3, 5));
        Scene a = base, b = base;
        const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 16.0f / 9, 0.05f, 100.0f);
        a.camera = proj * glm::lookAt(eye, glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
        const glm::vec3 moved = eye + glm::vec3(rng.uniform(-0.05f, 0.05f), 0, rng.uniform(-0.05f, 0.05f));
        b.camera = proj * glm::lookAt(moved, glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
        const ShadowFrustum fa = fit(a, 1024), fb = fit(b, 1024);
        ASSERT_FALSE(fa.empty || fb.empty);
        if (fa.window_size != fb.window_size) continue;
        ++same_size;
        // A fixed world point lands on the same texel lattice in both fits.
        for (const glm::vec3& p : {glm::vec3(1, 0, 2), glm::vec3(-3, 1, -4), glm::vec3(5, 2, 0)}) {
            const glm::vec4 ca = fa.view_projection * glm::vec4(p, 1), cb = fb.view_projection * glm::vec4(p, 1);
            const glm::vec2 shift = (glm::vec2(ca) - glm::vec2(cb)) * 0.5f * 1024.0f; // in texels
            EXPECT_NEAR(shift.x, std::round(shift.x), 2e-2f);
            EXPECT_NEAR(shift.y, std::round(shift.y), 2e-2f);
        }
    }
    EXPECT_GT(same_size, 150) << "the window size should rarely change for small camera moves";
}

TEST(ShadowFrustum, WindowSizeSteps) {
    float previous = 0;
    for (float e = 0.01f; e < 200; e *= 1.013f) {
        const float q = quantize_extent(e);
        EXPECT_GE(q, e);
        EXPECT_LE(q, std::max(e, 0.25f) * 1.0906f + 1e-5f); // at most one 2^(1/8) step above
        EXPECT_GE(q, previous);
        previous = q;
    }
}

TEST(ShadowFrustum, ZenithGrazingAndBrokenInputsStayFinite) {
    Rng rng(31);
    Scene s = random_scene(rng, 5);
    s.camera = glm::perspective(glm::radians(60.0f), 1.7f, 0.05f, 100.0f) *
               glm::lookAt(glm::vec3(0, 2.4f, 5.6f), glm::vec3(0, 0.6f, 0), glm::vec3(0, 1, 0));
    const glm::vec3 lights[] = {{0, 1, 0}, LightPath::from_angles(10, 1).direction, LightPath::from_angles(200, 5).direction,
                                {0, 0, 0}, {NAN, NAN, NAN}, {0, -1, 0}, {1e-20f, 1, 0}};
    for (const glm::vec3& l : lights) {
        s.light = l;
        const ShadowFrustum f = fit(s);
        ASSERT_FALSE(f.empty);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(f.view_projection[c][r])) << l.x << " " << l.y;
        EXPECT_GT(f.near_z, f.far_z);
    }
    // A broken camera matrix: the whole room counts as seen.
    s.light = {0, 1, 0};
    for (const glm::mat4& m : {glm::mat4(0.0f), glm::mat4(NAN)}) {
        s.camera = m;
        const ShadowFrustum f = fit(s);
        ASSERT_FALSE(f.empty);
        EXPECT_TRUE(in_clip(f.view_projection, glm::vec3(6, 0, 6), 1e-4f));
        EXPECT_TRUE(in_clip(f.view_projection, glm::vec3(-6, 2, -6), 1e-4f));
    }
    // Bodies with NaN positions are ignored, not spread into the frustum.
    s.camera = glm::perspective(glm::radians(60.0f), 1.7f, 0.05f, 100.0f) *
               glm::lookAt(glm::vec3(0, 2.4f, 5.6f), glm::vec3(0, 0.6f, 0), glm::vec3(0, 1, 0));
    s.spheres.push_back({NAN, 0, 0, 1});
    s.spheres.push_back({0, INFINITY, 0, 1});
    const ShadowFrustum f = fit(s);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(f.view_projection[c][r]));
}

TEST(ShadowFrustum, NothingToShadowWhenLookingAtTheSky) {
    Scene s;
    s.bounds = {{-6.3f, -0.3f, -6.3f}, {6.3f, 2.0f, 6.3f}};
    s.camera = glm::perspective(glm::radians(60.0f), 1.7f, 0.05f, 100.0f) *
               glm::lookAt(glm::vec3(0, 3, 0), glm::vec3(0, 10, 0.01f), glm::vec3(0, 0, -1));
    EXPECT_TRUE(fit(s).empty);
    s.spheres = {{0, 5, 0, 0.4f}}; // a tribble in the air in view: now there is something
    EXPECT_FALSE(fit(s).empty);
}
