// Shadows rendered in-process through the real renderer (OSMesa, llvmpipe)
// from hand-made frames, checked against a CPU ray caster of the same room
// and bodies: wherever the ray caster says a surface point is plainly lit
// (no caster anywhere near its path to the light) the frame shows it lit
// (no acne), wherever it is plainly shadowed the frame shows it dark (no
// leaks, no peter-panning), at the zenith, at grazing angles and between.
// Plus: the floor under a tribble is darker than beside it, shadows darken
// the frame, shadow.enabled=0 draws nothing, and the cache keeps the map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "demo/demo_world.h"
#include "core/data_paths.h"
#include "light/light_path.h"
#include "light/shadow_frustum.h"
#include "platform/platform.h"
#include "render/renderer.h"

using namespace tribbles;

namespace {

constexpr int kWidth = 400, kHeight = 300;

// --- the CPU ray caster ------------------------------------------------------
struct Hit {
    float t = INFINITY;
    glm::vec3 normal{0};
    int object = -1; // box index, or 100 + sphere index
};

void hit_box(const Box& b, int index, const glm::vec3& o, const glm::vec3& d, Hit* hit) {
    float t0 = -INFINITY, t1 = INFINITY;
    int axis = -1;
    float sign = 0;
    for (int a = 0; a < 3; ++a) {
        const float lo = b.center[a] - b.half_extents[a], hi = b.center[a] + b.half_extents[a];
        if (std::fabs(d[a]) < 1e-12f) {
            if (o[a] < lo || o[a] > hi) return;
            continue;
        }
        float ta = (lo - o[a]) / d[a], tb = (hi - o[a]) / d[a];
        float s = -1;
        if (ta > tb) std::swap(ta, tb), s = 1;
        if (ta > t0) t0 = ta, axis = a, sign = s;
        t1 = std::min(t1, tb);
    }
    if (t0 > t1 || t0 <= 0 || t0 >= hit->t || axis < 0) return;
    hit->t = t0;
    hit->normal = glm::vec3(0);
    hit->normal[axis] = sign;
    hit->object = index;
}

void hit_sphere(const BodyInstance& s, int index, const glm::vec3& o, const glm::vec3& d, Hit* hit) {
    const glm::vec3 oc = o - s.position;
    const float b = glm::dot(oc, d), c = glm::dot(oc, oc) - s.radius * s.radius;
    const float disc = b * b - c;
    if (disc < 0) return;
    const float t = -b - std::sqrt(disc);
    if (t <= 0 || t >= hit->t) return;
    hit->t = t;
    hit->normal = (o + d * t - s.position) / s.radius;
    hit->object = 100 + index;
}

struct World {
    std::vector<Box> boxes;
    std::vector<BodyInstance> bodies;
    Hit cast(const glm::vec3& o, const glm::vec3& d) const {
        Hit h;
        for (std::size_t i = 0; i < boxes.size(); ++i) hit_box(boxes[i], int(i), o, d, &h);
        for (std::size_t i = 0; i < bodies.size(); ++i) hit_sphere(bodies[i], int(i), o, d, &h);
        return h;
    }
    // The floor slab casts onto nothing and is not in the shadow map; a ray
    // leaving the floor's top face never meets it again.
    bool lit(const glm::vec3& p, const glm::vec3& n, const glm::vec3& light) const {
        return !(cast(p + n * 1e-4f, light).t < INFINITY);
    }
};

// --- rendering ---------------------------------------------------------------
struct Renders {
    Image on, off, dark;   // shadows on, shadows off, no direct light
    Image term;            // the receivers' shadow term itself (1 lit, 0 shadowed), shadows on
    ShadowFrustum frustum; // the one the renderer fitted for `on`
};

class ShadowRender : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        std::string error;
        PlatformDesc desc;
        desc.width = kWidth;
        desc.height = kHeight;
        platform_ = create_headless_platform(desc, &error).release();
        ASSERT_NE(platform_, nullptr) << error;
        tunables_ = new Tunables(tunables_at(Quality::High));
        tunables_->fur.enabled = false; // the ray caster knows spheres, not hair
        room_ = new Room;
        rebuild_renderer();
    }
    // A fresh renderer for the current settings (shadow.enabled and
    // shadow.pcf are compiled into the receivers at init).
    static void rebuild_renderer() {
        std::string error;
        DataPaths paths;
        ASSERT_TRUE(find_data_paths("tribbles_render_tests", &paths, &error)) << error;
        RendererDesc rd = renderer_desc(*tunables_, paths.shaders(), *room_);
        rd.wait_for_counters = true;
        delete renderer_;
        renderer_ = new Renderer;
        ASSERT_TRUE(renderer_->init(rd, &error)) << error;
        rd.shadow_term = true;
        delete term_renderer_;
        term_renderer_ = new Renderer;
        ASSERT_TRUE(term_renderer_->init(rd, &error)) << error;
    }
    static void TearDownTestSuite() {
        delete term_renderer_;
        delete renderer_;
        delete room_;
        delete tunables_;
        delete platform_;
    }
    void SetUp() override {
        *tunables_ = tunables_at(Quality::High);
        tunables_->shadow.cache = false;
        tunables_->fur.enabled = false;
    }

    static Image render(const FrameView& view, RenderCounters* counters = nullptr, Renderer* renderer = renderer_) {
        RenderCounters local;
        renderer->set_shadow(tunables_->shadow);
        renderer->draw(view, counters ? counters : &local);
        Image img;
        platform_->read_pixels(&img);
        return img;
    }
    static Renders render_three(FrameView view) {
        Renders r;
        tunables_->shadow.enabled = true;
        r.on = render(view);
        r.frustum = renderer_->shadow_frustum();
        r.term = render(view, nullptr, term_renderer_);
        tunables_->shadow.enabled = false;
        r.off = render(view);
        view.light_color = glm::vec3(0);
        r.dark = render(view);
        tunables_->shadow.enabled = true;
        return r;
    }

    static FrameView make_view(const glm::vec3& eye, const glm::vec3& target, const LightSample& light) {
        FrameView v;
        v.width = kWidth;
        v.height = kHeight;
        v.eye = eye;
        v.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
        v.projection = glm::perspective(glm::radians(60.0f), float(kWidth) / kHeight, 0.05f, 100.0f);
        v.light_direction = light.direction;
        v.light_marker = light.marker;
        v.light_color = light.color;
        v.ambient_color = light.ambient;
        return v;
    }

    static World world_of(const FrameView& v) {
        World w;
        w.boxes = room_->boxes();
        w.bodies = v.bodies;
        // The renderer draws a body as its fur's opaque core; fur is off here
        // (the caster knows spheres, not hair), so the core is what casts.
        for (BodyInstance& b : w.bodies) b.radius *= FurShape{}.core_fraction;
        return w;
    }

    static Platform* platform_;
    static Tunables* tunables_;
    static Room* room_;
    static Renderer* renderer_;
    static Renderer* term_renderer_; // the same settings drawing the shadow term (OUTPUT_SHADOW_TERM)
};
Platform* ShadowRender::platform_ = nullptr;
Tunables* ShadowRender::tunables_ = nullptr;
Room* ShadowRender::room_ = nullptr;
Renderer* ShadowRender::renderer_ = nullptr;
Renderer* ShadowRender::term_renderer_ = nullptr;

float luminance(const Image& img, int x, int y) {
    const std::uint8_t* p = img.pixel(x, y);
    return (0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]) / 255.0f;
}
float mean_luminance(const Image& img) {
    double sum = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) sum += luminance(img, x, y);
    return float(sum / (double(img.width) * img.height));
}

glm::vec2 to_pixel(const FrameView& v, const glm::vec3& p) {
    const glm::vec4 c = v.projection * v.view * glm::vec4(p, 1);
    return {(c.x / c.w * 0.5f + 0.5f) * v.width, (0.5f - c.y / c.w * 0.5f) * v.height};
}

glm::vec3 pixel_ray(const glm::mat4& inverse_vp, const FrameView& v, int x, int y, glm::vec3* origin) {
    const float nx = (x + 0.5f) / v.width * 2 - 1, ny = 1 - (y + 0.5f) / v.height * 2;
    const glm::vec4 a = inverse_vp * glm::vec4(nx, ny, -1, 1), b = inverse_vp * glm::vec4(nx, ny, 1, 1);
    *origin = glm::vec3(a) / a.w;
    return glm::normalize(glm::vec3(b) / b.w - *origin);
}

// A few tribbles: resting on the floor, one near a wall, one in the air.
std::vector<BodyInstance> some_tribbles() {
    const auto body = [](glm::vec3 p, float r, std::uint32_t id) {
        return BodyInstance{p, r, glm::quat(1, 0, 0, 0), glm::vec3(0.7f, 0.45f, 0.25f), glm::vec3(0), id};
    };
    return {body({0.5f, 0.4f, 0.5f}, 0.4f, 0), body({-2.5f, 0.3f, -1.5f}, 0.3f, 1), body({2.0f, 1.5f, -2.0f}, 0.35f, 2),
            body({-5.5f, 0.45f, 3.0f}, 0.45f, 3), body({3.5f, 0.25f, 3.5f}, 0.25f, 4)};
}

struct Agreement {
    int lit_checked = 0, lit_wrong = 0, shadow_checked = 0, shadow_wrong = 0;
};

// Compares every unambiguous pixel with the ray caster's answer.
Agreement check_against_ray_caster(const FrameView& v, const Renders& r, const World& w, const ShadowFrustum& f,
                                   int pcf, std::string* worst) {
    Agreement a;
    const glm::mat4 inverse_vp = glm::inverse(v.projection * v.view);
    const glm::vec3 L = v.light_direction;
    // Light-space distance within which the filter and the biases blur the answer.
    const float blur = (0.5f * pcf + 3.0f) * std::max(f.texel_size.x, f.texel_size.y);
    std::vector<int> object(std::size_t(v.width) * v.height);
    std::vector<Hit> hits(object.size());
    for (int y = 0; y < v.height; ++y)
        for (int x = 0; x < v.width; ++x) {
            glm::vec3 o;
            const glm::vec3 d = pixel_ray(inverse_vp, v, x, y, &o);
            hits[std::size_t(y) * v.width + x] = w.cast(o, d);
            object[std::size_t(y) * v.width + x] = hits[std::size_t(y) * v.width + x].object;
        }
    for (int y = 1; y + 1 < v.height; ++y)
        for (int x = 1; x + 1 < v.width; ++x) {
            const std::size_t i = std::size_t(y) * v.width + x;
            const Hit& h = hits[i];
            if (h.object < 0) continue;
            bool edge = false; // silhouettes: the pixel may show either object
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) edge |= object[i + dy * v.width + dx] != h.object;
            if (edge) continue;
            const glm::vec3& n = h.normal;
            if (glm::dot(n, L) < 0.1f) continue; // turned away or at the terminator: no direct light to test
            glm::vec3 o;
            const glm::vec3 d = pixel_ray(inverse_vp, v, x, y, &o);
            const glm::vec3 p = o + d * h.t;
            // Points of the receiver's tangent plane whose light-space offset
            // from p circles at the blur radius: the answer must be the same
            // at all of them (and at p) to count as unambiguous.
            const glm::vec3 t1 = glm::normalize(glm::cross(n, std::fabs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
            const glm::vec3 t2 = glm::cross(n, t1);
            const glm::mat2 J(glm::dot(t1, f.basis.right), glm::dot(t1, f.basis.up), glm::dot(t2, f.basis.right),
                              glm::dot(t2, f.basis.up));
            if (std::fabs(glm::determinant(J)) < 1e-3f) continue;
            const glm::mat2 Ji = glm::inverse(J);
            const bool centre = w.lit(p, n, L);
            bool clear = true;
            for (int k = 0; k < 12 && clear; ++k) {
                const float phi = 6.2831853f * k / 12;
                const glm::vec2 ab = Ji * (blur * glm::vec2(std::cos(phi), std::sin(phi)));
                clear = w.lit(p + t1 * ab.x + t2 * ab.y, n, L) == centre;
            }
            if (!clear) continue;
            const float off = luminance(r.off, x, y), dark = luminance(r.dark, x, y);
            if (off - dark < 0.04f) continue; // too little direct light to tell
            // The visibility the receiver applied, read from its own output:
            // (on - dark) / (off - dark) no longer isolates it, as the sky
            // term's bounce follows the sun's colour that `dark` turns off.
            const float vis = luminance(r.term, x, y);
            const bool wrong = centre ? vis < 0.9f : vis > 0.1f;
            (centre ? a.lit_checked : a.shadow_checked) += 1;
            if (wrong) {
                (centre ? a.lit_wrong : a.shadow_wrong) += 1;
                if (worst->empty())
                    *worst = std::string(centre ? "acne" : "leak") + " at pixel " + std::to_string(x) + "," +
                             std::to_string(y) + " world " + std::to_string(p.x) + "," + std::to_string(p.y) + "," +
                             std::to_string(p.z) + " visibility " + std::to_string(vis);
            }
        }
    return a;
}

} // namespace

TEST_F(ShadowRender, FloorUnderATribbleIsDarkerThanBesideIt) {
    // A tribble resting at (1, 0.4, 0); the light from the east-north-east at
    // 40 degrees; a camera high on the far side looking down at the shadow.
    const LightSample light = LightPath::from_angles(70, 40);
    FrameView v = make_view({-1.5f, 6.0f, 3.5f}, {0.0f, 0.0f, 0.0f}, light);
    v.bodies = {BodyInstance{{1, 0.4f, 0}, 0.4f, glm::quat(1, 0, 0, 0), glm::vec3(0.7f, 0.45f, 0.25f), glm::vec3(0), 0}};
    // Where the ray from the light through the tribble's centre meets the floor.
    const glm::vec3 c = v.bodies[0].position;
    const glm::vec3 under = c - light.direction * (c.y / light.direction.y);
    const glm::vec3 away = glm::normalize(glm::cross(light.direction, glm::vec3(0, 1, 0)));
    const glm::vec3 beside = under + away * 1.5f;
    const World w = world_of(v);
    ASSERT_FALSE(w.lit(under, {0, 1, 0}, light.direction)) << "test setup: the point must be in the analytic shadow";
    ASSERT_TRUE(w.lit(beside, {0, 1, 0}, light.direction));

    const Renders r = render_three(v);
    const auto sample = [&](const Image& img, const glm::vec3& p) {
        const glm::vec2 px = to_pixel(v, p);
        float sum = 0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) sum += luminance(img, int(px.x) + dx, int(px.y) + dy);
        return sum / 9;
    };
    // The camera sees the floor there, not the tribble.
    glm::vec3 o;
    const glm::vec2 px = to_pixel(v, under);
    const glm::vec3 d = pixel_ray(glm::inverse(v.projection * v.view), v, int(px.x), int(px.y), &o);
    ASSERT_EQ(w.cast(o, d).object, 0) << "test setup: the camera must see the floor under the tribble";

    const float shadowed = sample(r.on, under), lit = sample(r.on, beside);
    EXPECT_LT(shadowed, 0.6f * lit) << "floor under the tribble " << shadowed << ", beside it " << lit;
    EXPECT_GT(sample(r.off, under), 0.9f * lit) << "without shadows the same spot is lit";
    EXPECT_NEAR(sample(r.on, beside), sample(r.off, beside), 2.0f / 255) << "beside the shadow nothing changes";
}

TEST_F(ShadowRender, MatchesARayCasterFromZenithToGrazing) {
    // Fewest unambiguously shadowed pixels of any case (measured: see the
    // printed counts), so a change that stops testing shadows fails here.
    constexpr int kMinShadowChecked = 100; // the zenith: 172 to 204
    struct Case {
        float azimuth, elevation;
    };
    const Case lights[] = {{0, 90}, {20, 72}, {70, 55}, {160, 40}, {230, 25}, {300, 15}, {35, 9}, {125, 5}};
    struct Camera {
        glm::vec3 eye, target;
    };
    const Camera cameras[] = {{{-5.0f, 7.5f, 7.5f}, {0.5f, 0.0f, -0.5f}}, {{4.5f, 1.6f, 4.5f}, {-1.0f, 0.5f, -1.5f}}};
    for (int pcf : {1, 3, 5}) {
        tunables_->shadow.pcf = pcf;
        rebuild_renderer();
        for (const Case& c : lights)
            for (const Camera& cam : cameras) {
                FrameView v = make_view(cam.eye, cam.target, LightPath::from_angles(c.azimuth, c.elevation));
                v.bodies = some_tribbles();
                const Renders r = render_three(v);
                std::string worst;
                const Agreement a = check_against_ray_caster(v, r, world_of(v), r.frustum, pcf, &worst);
                SCOPED_TRACE("pcf " + std::to_string(pcf) + ", light azimuth " + std::to_string(c.azimuth) +
                             " elevation " + std::to_string(c.elevation) + ", camera at " +
                             std::to_string(cam.eye.x) + "," + std::to_string(cam.eye.y) + ": " + worst);
                EXPECT_GT(a.lit_checked, 2000);
                // "No leaks" means something only if shadowed pixels were looked at.
                std::printf("pcf %d light %g/%g camera %d: %d lit, %d shadowed pixels checked\n", pcf, c.azimuth,
                            c.elevation, int(&cam - cameras), a.lit_checked, a.shadow_checked);
                EXPECT_GT(a.shadow_checked, kMinShadowChecked);
                // Every plainly lit pixel lit, every plainly shadowed pixel dark
                // (a handful allowed for the sphere's facets against the true sphere).
                EXPECT_LE(a.lit_wrong, a.lit_checked / 2000 + 2) << a.lit_wrong << " of " << a.lit_checked << " lit pixels show acne";
                EXPECT_LE(a.shadow_wrong, a.shadow_checked / 2000 + 2)
                    << a.shadow_wrong << " of " << a.shadow_checked << " shadowed pixels show light";
            }
    }
    tunables_->shadow.pcf = 3;
    rebuild_renderer();
}

TEST_F(ShadowRender, ShadowsDarkenTheFrame) {
    FrameView v = make_view({0, 2.4f, 5.6f}, {0, 0.8f, 0}, LightPath::from_angles(35, 45));
    v.bodies = some_tribbles();
    const Renders r = render_three(v);
    EXPECT_LT(mean_luminance(r.on), mean_luminance(r.off) - 0.01f);
}

TEST_F(ShadowRender, DisabledShadowsDrawNothing) {
    FrameView v = make_view({0, 2.4f, 5.6f}, {0, 0.8f, 0}, LightPath::from_angles(35, 45));
    v.bodies = some_tribbles();
    tunables_->shadow.enabled = false;
    RenderCounters off;
    render(v, &off);
    const std::uint64_t renders_before = renderer_->shadow_stats().renders;
    RenderCounters off2;
    render(v, &off2);
    EXPECT_EQ(renderer_->shadow_stats().renders, renders_before);
    tunables_->shadow.enabled = true;
    RenderCounters on;
    render(v, &on);
    EXPECT_EQ(renderer_->shadow_stats().renders, renders_before + 1);
    EXPECT_EQ(on.draw_calls, off.draw_calls + 2) << "the shadow pass adds the bodies' and the walls' depth draws";
}

TEST_F(ShadowRender, ShadowsOffAtInitBuildReceiversWithoutTheLookup) {
    FrameView v = make_view({0, 2.4f, 5.6f}, {0, 0.8f, 0}, LightPath::from_angles(35, 45));
    v.bodies = some_tribbles();
    tunables_->shadow.enabled = false;
    const Image runtime_off = render(v);
    rebuild_renderer();
    const Image built_off = render(v);
    tunables_->shadow.enabled = true; // too late: nothing reads a map now
    RenderCounters counters;
    const Image asked_on = render(v, &counters);
    EXPECT_EQ(renderer_->shadow_stats().renders, 0u);
    EXPECT_EQ(built_off.rgba, runtime_off.rgba);
    EXPECT_EQ(asked_on.rgba, runtime_off.rgba);
    rebuild_renderer(); // back to shadows for the other tests
}

TEST_F(ShadowRender, CacheKeepsTheMapUntilSomethingMoves) {
    FrameView v = make_view({0, 2.4f, 5.6f}, {0, 0.8f, 0}, LightPath::from_angles(35, 45));
    v.bodies = some_tribbles();
    tunables_->shadow.cache = false;
    const Image fresh = render(v);
    tunables_->shadow.cache = true;
    const std::uint64_t before = renderer_->shadow_stats().renders, cached_before = renderer_->shadow_stats().cached;
    render(v);
    const Image kept = render(v);
    render(v);
    EXPECT_EQ(renderer_->shadow_stats().renders, before + 1);
    EXPECT_EQ(renderer_->shadow_stats().cached, cached_before + 2);
    EXPECT_EQ(kept.rgba, fresh.rgba) << "a kept map gives the same pixels as a fresh one";
    v.bodies[0].position.y += 0.01f; // a caster moved
    render(v);
    EXPECT_EQ(renderer_->shadow_stats().renders, before + 2);
    v.light_direction = LightPath::from_angles(36, 45).direction; // the light moved
    render(v);
    EXPECT_EQ(renderer_->shadow_stats().renders, before + 3);
}

TEST_F(ShadowRender, KeptWallsUnderMovingCastersGiveTheFreshMap) {
    FrameView v = make_view({0, 2.4f, 5.6f}, {0, 0.8f, 0}, LightPath::from_angles(35, 45));
    v.bodies = some_tribbles();
    tunables_->shadow.static_cache = true;
    render(v);
    render(v); // the frustum repeated: the walls' depth is kept from here
    const std::uint64_t kept_before = renderer_->shadow_stats().static_kept;
    v.bodies[0].position += glm::vec3(0.2f, 0.1f, 0.0f); // casters move, the light and the frustum do not
    v.bodies[1].position.x += 0.3f;
    const Image kept = render(v);
    std::vector<std::uint16_t> kept_map, fresh_map;
    renderer_->read_shadow_map(&kept_map);
    ASSERT_EQ(renderer_->shadow_stats().static_kept, kept_before + 1) << "the map started from the kept walls";
    tunables_->shadow.static_cache = false;
    const Image fresh = render(v);
    renderer_->read_shadow_map(&fresh_map);
    ASSERT_FALSE(fresh_map.empty());
    EXPECT_EQ(std::count(kept_map.begin(), kept_map.end(), 0xffff) < std::ptrdiff_t(kept_map.size()), true)
        << "something was drawn into the map";
    int differ = 0, first = -1;
    for (std::size_t i = 0; i < kept_map.size(); ++i)
        if (kept_map[i] != fresh_map[i] && differ++ == 0) first = int(i);
    EXPECT_EQ(differ, 0) << "kept walls + moving casters = a fresh map, texel for texel; first at " << first << ": "
                         << (first >= 0 ? kept_map[std::size_t(first)] : 0) << " vs "
                         << (first >= 0 ? fresh_map[std::size_t(first)] : 0);
    EXPECT_EQ(kept.rgba, fresh.rgba);
    v.light_direction = LightPath::from_angles(36, 45).direction; // the light moved: the walls are redrawn
    tunables_->shadow.static_cache = true;
    render(v);
    EXPECT_EQ(renderer_->shadow_stats().static_kept, kept_before + 1);
}
