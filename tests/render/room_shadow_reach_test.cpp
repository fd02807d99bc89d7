// The room drawn patch by patch (render/room_mesh.h), the patches no shadow
// can reach without the shadow lookup (render/room_shadow_reach.h): the test
// must never miss a caster, and the frame must not change.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "render/room_mesh.h"
#include "render/room_shadow_reach.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

RoomPatch floor_patch(float x0, float z0, float size) {
    return {glm::vec3(x0, 0, z0), glm::vec3(x0 + size, 0, z0), glm::vec3(x0 + size, 0, z0 + size),
            glm::vec3(x0, 0, z0 + size)};
}

ShadowReach reach_of(const ShadowCasters& c) {
    ShadowReach r;
    r.begin(c);
    return r;
}

// Whether the ray from p toward the light meets the sphere or the box.
bool ray_hits(const glm::vec3& p, const glm::vec3& l, const ShadowCasterSphere& s) {
    const glm::vec3 oc = s.center - p;
    const float t = glm::dot(oc, l);
    return t > 0.0f && glm::dot(oc, oc) - t * t <= s.radius * s.radius;
}

bool ray_hits(const glm::vec3& p, const glm::vec3& l, const Box& b) {
    float lo = 0.0f, hi = INFINITY;
    for (int i = 0; i < 3; ++i) {
        const float a = (b.center[i] - b.half_extents[i] - p[i]) / l[i], c = (b.center[i] + b.half_extents[i] - p[i]) / l[i];
        lo = std::max(lo, std::min(a, c));
        hi = std::min(hi, std::max(a, c));
    }
    return lo <= hi;
}

} // namespace

TEST(RoomShadowReach, SphereShadowFollowsTheLight) {
    ShadowCasters c;
    c.light_direction = glm::normalize(glm::vec3(1, 1, 0)); // 45 degrees from +x
    c.spheres.push_back({glm::vec3(0, 1, 0), 0.2f});
    const ShadowReach r = reach_of(c);
    EXPECT_TRUE(r.may_shade(floor_patch(-1.25f, -0.25f, 0.5f), -1)); // where the shadow falls: x = -1
    EXPECT_FALSE(r.may_shade(floor_patch(-0.25f, -0.25f, 0.5f), -1)); // right below it: lit
    EXPECT_FALSE(r.may_shade(floor_patch(-1.25f, 1.0f, 0.5f), -1));   // beside the shadow
}

TEST(RoomShadowReach, FilterReachWidensTheOutline) {
    ShadowCasters c;
    c.spheres.push_back({glm::vec3(0, 1, 0), 0.2f}); // light overhead: shadow of radius 0.2 at the origin
    const RoomPatch patch = floor_patch(0.25f, -0.1f, 0.2f); // 5 cm beyond the outline
    c.reach = 0.04f;
    EXPECT_FALSE(reach_of(c).may_shade(patch, -1));
    c.reach = 0.06f;
    EXPECT_TRUE(reach_of(c).may_shade(patch, -1));
}

TEST(RoomShadowReach, FilterReachFollowsTheTexels) {
    // A 10 m window over 1000 texels: 1 cm texels; pcf 3, normal offset 1.
    const glm::mat4 vp = glm::ortho(-5.0f, 5.0f, -5.0f, 5.0f, 0.0f, 20.0f);
    EXPECT_NEAR(shadow_filter_reach(vp, 1000, 3, 1.0f), (1.5f + 2.0f + 1.0f + 1.0f) * 0.01f + 0.005f, 1e-5f);
    EXPECT_GT(shadow_filter_reach(vp, 500, 3, 1.0f), shadow_filter_reach(vp, 1000, 3, 1.0f));
    EXPECT_GT(shadow_filter_reach(vp, 1000, 5, 1.0f), shadow_filter_reach(vp, 1000, 3, 1.0f));
}

TEST(RoomShadowReach, NeverMissesACaster) {
    // Random lights, patches and casters: wherever a ray from the patch to the
    // light meets a caster, the patch must count as reachable.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), pos(0.0f, 1.0f);
    const Room room;
    const std::array<Box, 4> walls = room.walls();
    int shaded = 0, skipped = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        ShadowCasters c;
        c.light_direction = glm::normalize(glm::vec3(u(rng), 0.15f + pos(rng), u(rng)));
        c.boxes = std::vector<Box>(walls.begin(), walls.end());
        for (int i = 0; i < 6; ++i)
            c.spheres.push_back({glm::vec3(5 * u(rng), 1.5f * pos(rng) + 0.1f, 5 * u(rng)), 0.02f + 0.3f * pos(rng) * pos(rng)});
        const ShadowReach r = reach_of(c);
        const RoomPatch patch = floor_patch(5 * u(rng), 5 * u(rng), 0.5f);
        bool hit = false;
        for (int k = 0; k < 64 && !hit; ++k) {
            const glm::vec3 p = patch[0] + glm::vec3(0.5f * pos(rng), 0, 0.5f * pos(rng));
            for (const ShadowCasterSphere& s : c.spheres) hit = hit || ray_hits(p, c.light_direction, s);
            for (const Box& b : c.boxes) hit = hit || ray_hits(p, c.light_direction, b);
        }
        if (hit) {
            ++shaded;
            EXPECT_TRUE(r.may_shade(patch, -1)) << "trial " << trial;
        } else if (!r.may_shade(patch, -1)) {
            ++skipped;
        }
    }
    EXPECT_GT(shaded, 50);
    EXPECT_GT(skipped, 50) << "the test lets almost nothing skip the lookup";
}

TEST(RoomShadowReach, ABoxDoesNotShadeItsOwnFaces) {
    const Room room;
    const std::array<Box, 4> walls = room.walls();
    ShadowCasters c;
    c.light_direction = glm::normalize(glm::vec3(1, 0.3f, 0.2f)); // low, from +x
    c.boxes = std::vector<Box>(walls.begin(), walls.end());
    const ShadowReach r = reach_of(c);
    // The -x wall's inner face (x = -6), lit from +x across the empty room.
    const RoomPatch face = {glm::vec3(-6, 0.5f, 0), glm::vec3(-6, 0.5f, 0.5f), glm::vec3(-6, 1.0f, 0.5f),
                            glm::vec3(-6, 1.0f, 0)};
    EXPECT_FALSE(r.may_shade(face, 0)); // box 1 of the room, caster 0: its own solid
    EXPECT_TRUE(r.may_shade(face, -1));
}

TEST(RoomMesh, PatchesTileEveryFace) {
    const Room room;
    const std::vector<Box> boxes = room.boxes();
    const RoomMesh m = make_room_mesh(boxes, 1.0f, 0.5f);
    MeshData whole;
    for (const Box& b : boxes) append_box(whole, b, 1.0f);
    auto area = [](const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
        return 0.5f * glm::length(glm::cross(b - a, c - a));
    };
    double whole_area = 0, patch_area = 0;
    for (std::size_t i = 0; i < whole.indices.size(); i += 3)
        whole_area += area(whole.vertices[whole.indices[i]].position, whole.vertices[whole.indices[i + 1]].position,
                           whole.vertices[whole.indices[i + 2]].position);
    ASSERT_EQ(m.mesh.indices.size(), m.patches.size() * kIndicesPerPatch);
    for (const RoomMeshPatch& p : m.patches) {
        patch_area += area(p.corners[0], p.corners[1], p.corners[2]) + area(p.corners[0], p.corners[2], p.corners[3]);
        EXPECT_LE(glm::distance(p.corners[0], p.corners[1]), 0.5f + 1e-5f);
        EXPECT_LE(glm::distance(p.corners[0], p.corners[3]), 0.5f + 1e-5f);
        EXPECT_NEAR(glm::dot(glm::cross(p.corners[1] - p.corners[0], p.corners[2] - p.corners[0]), p.normal),
                    2.0f * area(p.corners[0], p.corners[1], p.corners[2]), 1e-4f) << "winding";
    }
    EXPECT_NEAR(patch_area, whole_area, 1e-2);
    EXPECT_TRUE(m.patches.front().floor_top);
    EXPECT_EQ(m.patches.front().normal, glm::vec3(0, 1, 0));
    for (const RoomMeshPatch& p : m.patches) EXPECT_EQ(p.box == 0, p.first < m.wall_first_index);
    // uv stays the face's: metres along its axes, as append_box gives.
    for (const Vertex& v : m.mesh.vertices)
        if (v.normal.y > 0.5f && v.position.y < 0.01f) {
            EXPECT_NEAR(v.uv.x, v.position.x, 1e-5f);
        }
}

TEST(RoomShadowReach, TheFrameIsTheSameWithoutTheSkippedLookups) {
    // A low light from the side: long tribble shadows on the floor and the
    // walls' shadows across it; every kernel width. The lookup everywhere
    // (whole faces) against the patches and the skipped lookups.
    for (const char* pcf : {"shadow.pcf=1", "shadow.pcf=3"}) {
        Image frames[2];
        for (int skip = 0; skip < 2; ++skip) {
            RenderHarness h(320, 180, {pcf, skip ? "render.room_shadow_reach=1" : "render.room_shadow_reach=0"});
            ASSERT_TRUE(h.ok()) << h.error();
            FrameView v = h.view(glm::vec3(-4.0f, 2.5f, 4.5f), glm::vec3(1.0f, 0.0f, -1.0f),
                                 glm::normalize(glm::vec3(0.8f, 0.45f, -0.4f)));
            v.bodies.push_back(tribble(glm::vec3(0.0f, 0.3f, 0.0f), 0.3f, glm::vec3(0.6f, 0.4f, 0.2f), 1));
            v.bodies.push_back(tribble(glm::vec3(-2.0f, 0.25f, 1.5f), 0.25f, glm::vec3(0.8f, 0.8f, 0.7f), 2));
            v.bodies.push_back(tribble(glm::vec3(3.0f, 1.2f, -2.0f), 0.3f, glm::vec3(0.4f, 0.3f, 0.3f), 3));
            frames[skip] = h.render(v);
        }
        // Whole faces against half-metre patches: the interpolated lookup
        // point rounds a little differently; a shadow missed is tens of steps.
        int worst = 0, off = 0;
        for (std::size_t i = 0; i < frames[0].rgba.size(); ++i) {
            const int d = std::abs(int(frames[0].rgba[i]) - int(frames[1].rgba[i]));
            worst = std::max(worst, d);
            off += d > 8;
        }
        EXPECT_LE(off, 0) << pcf << ": the skipped lookups changed pixels (worst " << worst << ")";
    }
}
