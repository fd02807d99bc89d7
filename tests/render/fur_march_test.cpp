// The ray-marched coat (fur.march, render/fur_march.h) drawn for real against
// the shells it stands for: a close tribble (bent by its motion, on a beat,
// resting on the floor) and a crowd (overlapping coats, far ones at fewer
// shells, tribbles in front of each other and of the walls), at full and at
// half resolution. Lit per sample (fur.march=2) the march is the shells'
// image within the difference of a flat triangle and the sphere it stands
// on; lit per pixel (fur.march=1) a little further. Each tolerance fails
// when the property breaks: without the per-sample depth test the crowd
// (its sunk tribble) drops to 32.8 dB, without undoing the bend the close
// tribble to SSIM 0.76, without the per-pixel shadow lookup the crowd to
// 27.4 dB.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/region_error.h"
#include "fur/fur_bend.h"
#include "gfx/shader.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

constexpr int kWidth = 320, kHeight = 240;

PixelMask none() { return PixelMask{kWidth, kHeight, std::vector<std::uint8_t>(kWidth * kHeight, 0)}; }

// A frame and where its tribbles' fur may lie (their marks, dilated).
struct Shot {
    Image image;
    PixelMask fur;
};

FrameView close_scene(const RenderHarness& h) {
    BodyInstance b = tribble({0.0f, 0.35f, 0.0f}, 0.35f, {0.32f, 0.15f, 0.06f});
    b.velocity_mean = glm::vec3(3.0f, 0.0f, 1.0f);
    FrameView v = h.view(b.position + glm::vec3(0.0f, 0.3f, 0.95f), b.position, {0.5f, 0.8f, 0.35f});
    v.bodies.push_back(b);
    v.time = 10.3;
    v.beat = 0.6f;
    return v;
}

FrameView crowd_scene(const RenderHarness& h) {
    FrameView v = h.view({0.0f, 0.7f, 2.2f}, {0.0f, 0.25f, -1.0f}, {-0.4f, 0.7f, -0.6f}); // sun behind: the rim light
    const glm::vec3 colors[3] = {{0.5f, 0.35f, 0.15f}, {0.8f, 0.8f, 0.75f}, {0.3f, 0.2f, 0.1f}};
    for (int i = 0; i < 9; ++i) {
        const float r = 0.2f + 0.05f * float(i % 3);
        BodyInstance b = tribble({-1.2f + 0.3f * float(i), r, 0.6f - 0.7f * float(i % 4)}, r, colors[i % 3],
                                 std::uint32_t(i + 1));
        b.velocity_mean = glm::vec3(float(i % 3) - 1.0f, 0.0f, 0.5f * float(i % 2)) * 2.0f;
        v.bodies.push_back(b);
    }
    // Sunk into the floor, whose edge through the coat hides its inner
    // shells behind the outer ones' crossings there.
    v.bodies.push_back(tribble({0.45f, 0.05f, 0.9f}, 0.25f, colors[1], 10));
    v.time = 4.1;
    v.beat = 0.3f;
    return v;
}

// A tribble at rest close up: its bend is the sag alone, inside the inward
// clamp's reach, so each crossing is one sphere (shaders/fur_march.frag).
FrameView resting_scene(const RenderHarness& h) {
    BodyInstance b = tribble({0.0f, 0.35f, 0.0f}, 0.35f, {0.5f, 0.35f, 0.15f});
    FrameView v = h.view(b.position + glm::vec3(0.6f, 0.5f, 0.7f), b.position, {0.5f, 0.8f, 0.35f});
    v.bodies.push_back(b);
    v.time = 7.9;
    return v;
}

// The scene's first tribble's bend, in fur depths (render/fur_pass.cpp).
float first_bend(const FrameView& v) {
    const BodyInstance& b = v.bodies.front();
    return glm::length(fur_bend(v.gravity, b.velocity_mean, b.orientation, FurBendParams{}));
}

// `extra`: one more setting.
Shot render(FrameView (*scene)(const RenderHarness&), const std::string& march, const std::string& scale,
            const char* extra = "fur.enabled=1") {
    const std::string m = "fur.march=" + march, s = "fur.scale=" + scale;
    RenderHarness h(kWidth, kHeight, {m.c_str(), s.c_str(), "fur.scale_min_height=1", extra});
    EXPECT_TRUE(h.ok()) << h.error();
    if (!h.ok()) return {Image(kWidth, kHeight), none()};
    const Image image = h.render(scene(h));
    return {image, dilate(PixelMask{kWidth, kHeight, h.coverage()}, 2)};
}

// The march's fur-region error against the shells' image of the same scene.
RegionError against_shells(FrameView (*scene)(const RenderHarness&), const char* name, const std::string& march,
                           const std::string& scale) {
    const Shot shells = render(scene, "0", scale), marched = render(scene, march, scale);
    const RegionError e = frame_error(shells.image, marched.image, shells.fur, none()).fur;
    if (const char* dir = std::getenv("FUR_MARCH_TEST_SAVE")) { // to look at them
        const std::string base = std::string(dir) + "/" + name + "_" + march + "_" + scale;
        write_png(base + "_shells.png", shells.image, nullptr);
        write_png(base + "_march.png", marched.image, nullptr);
    }
    std::printf("%s, fur.march=%s, fur.scale=%s: fur-region SSIM %.4f, PSNR %.1f dB over %d pixels\n", name,
                march.c_str(), scale.c_str(), e.ssim, e.psnr, e.pixels);
    return e;
}

// The presets' march (fur.march=1) against the march with `setting`, on one
// scene: the error a per-pixel saving makes against what it stands for.
RegionError against_march_with(FrameView (*scene)(const RenderHarness&), const char* setting, const char* what) {
    const Shot preset = render(scene, "1", "1"), other = render(scene, "1", "1", setting);
    const RegionError e = frame_error(other.image, preset.image, other.fur, none()).fur;
    std::printf("%s, %s: fur-region SSIM %.4f, PSNR %.1f dB\n", scene == close_scene ? "close" : "crowd", what, e.ssim,
                e.psnr);
    return e;
}

} // namespace

TEST(FurMarch, LitPerSampleMatchesTheShells) {
    for (auto scene : {close_scene, crowd_scene}) {
        const RegionError e = against_shells(scene, scene == close_scene ? "close" : "crowd", "2", "1");
        EXPECT_GT(e.pixels, 4000);
        EXPECT_GE(e.ssim, scene == close_scene ? 0.95 : 0.98); // measured 0.958, 0.987
        EXPECT_GE(e.psnr, 36.0);                               // 39.0, 38.9 dB
    }
}

TEST(FurMarch, LitPerPixelStaysCloseToTheShells) {
    for (auto scene : {close_scene, crowd_scene}) {
        const RegionError e = against_shells(scene, scene == close_scene ? "close" : "crowd", "1", "1");
        // measured 0.944, 0.978 (0.9575, 0.981 with the hair lit per sample)
        EXPECT_GE(e.ssim, scene == close_scene ? 0.935 : 0.975);
        EXPECT_GE(e.psnr, 34.0); // 34.5, 34.4 dB (39.0, 36.3)
    }
}

TEST(FurMarch, MarchesIntoTheReducedTarget) {
    const RegionError e = against_shells(crowd_scene, "crowd", "1", "0.5");
    EXPECT_GE(e.ssim, 0.98); // measured 0.9885
    EXPECT_GE(e.psnr, 35.0); // 38.1 dB
}

// The variants no preset draws today still build: lit per sample or per
// pixel, with the benchmark's shadow term, the marched self-shadow
// (reference), every shading term, without shadows, with each of the
// per-pixel savings, off the beat and without the skips.
TEST(FurMarch, EveryVariantCompiles) {
    RenderHarness h(16, 16); // for its GL context
    ASSERT_TRUE(h.ok()) << h.error();
    const std::string dir = std::string(TRIBBLES_SOURCE_DIR) + "/shaders";
    const std::vector<std::string> full = {"SHADOW_PCF 3", "FUR_SKY 1", "FUR_HAIR_HUE 1", "FUR_RIM 1"};
    for (const char* exact : {"FUR_MARCH_EXACT 1", ""})
        for (const char* extra : {"OUTPUT_SHADOW_TERM 1", "FUR_SELF_SHADOW 8", "FUR_SELF_SHADOW 1", "SHADOW_PCF 0",
                                  "FUR_MARCH_PIXEL_LIGHT 1", "FUR_MARCH_PIXEL_TREMBLE 1", "FUR_MARCH_SCREEN_LOD 1",
                                  "FUR_STILL 1", "FUR_MARCH_NO_SKIPS 1", "FUR_MARCH_FAST_TREMBLE 1"}) {
            std::vector<std::string> defines = full;
            if (*exact) defines.push_back(exact);
            if (std::string(extra) == "SHADOW_PCF 0") defines[0] = extra;
            else defines.push_back(extra);
            std::string error;
            EXPECT_TRUE(gl::build_program({dir, "fur_march", defines}, &error)) << exact << " " << extra << ": " << error;
        }
}

// The hair's own light once per pixel at its samples' coverage-weighted mean
// (fur.march_pixel_light, the presets') against the march lighting every
// sample, on the close tribble on a beat and the crowd.
TEST(FurMarch, LitOncePerPixelStaysCloseToPerSample) {
    for (auto scene : {close_scene, crowd_scene}) {
        const RegionError e =
            against_march_with(scene, "fur.march_pixel_light=0", "lit once per pixel against per sample");
        EXPECT_GE(e.ssim, scene == close_scene ? 0.98 : 0.99); // measured 0.9864, 0.9926
        EXPECT_GE(e.psnr, 35.0);                               // 36.6, 36.6 dB
    }
}

// The hair's mip level from the quad's screen derivatives
// (fur.march_screen_lod, the presets') against each sample's worked out from
// the ray (the footprint on the crossing's tangent plane, the warp
// differenced), on the close tribble, whose face seams cross the view, and
// the crowd (measured 0.9972 / 50.6 dB and 0.9990 / 50.9 dB). Without the
// seam guard, blurred lines along the seams: 0.9955 / 49.0 dB and 0.9980;
// the derivatives scaled by 0.7: 0.9555 and 0.9902.
TEST(FurMarch, ScreenLodStaysCloseToPerSampleLod) {
    for (auto scene : {close_scene, crowd_scene}) {
        const RegionError e =
            against_march_with(scene, "fur.march_screen_lod=0", "hair lod from screen derivatives against per sample");
        EXPECT_GE(e.ssim, scene == close_scene ? 0.9965 : 0.9985);
        EXPECT_GE(e.psnr, 50.0);
    }
}

// What fur.march_skips leaves out (the tremble and the hairs' stretch off the
// beat, the clamp's spheres for a bend inside its reach) changes no pixel: a
// resting tribble and a bent one, off the beat and on it, drawn with the
// skips and without are the same image.
TEST(FurMarch, SkipsChangeNoPixel) {
    for (auto scene : {resting_scene, close_scene}) {
        for (float beat : {0.0f, 0.6f}) {
            RenderHarness h(kWidth, kHeight, {"fur.march=1"});
            ASSERT_TRUE(h.ok()) << h.error();
            FrameView v = scene(h);
            v.beat = beat;
            const bool resting = scene == resting_scene;
            if (resting) EXPECT_LT(first_bend(v), kMaxInwardBend); // the one-sphere crossing
            else EXPECT_GT(first_bend(v), kMaxInwardBend);         // the clamp's steps
            const Image skips = h.render(v);
            const PixelMask fur = dilate(PixelMask{kWidth, kHeight, h.coverage()}, 2);
            const Image all = RenderHarness(kWidth, kHeight, {"fur.march=1", "fur.march_skips=0"}).render(v);
            int differ = 0;
            for (std::size_t i = 0; i < all.rgba.size(); ++i) differ += all.rgba[i] != skips.rgba[i];
            const RegionError e = frame_error(all, skips, fur, none()).fur;
            std::printf("%s, beat %.1f: %d of %zu channels differ, fur SSIM %.5f, PSNR %.1f dB\n",
                        resting ? "resting" : "bent", beat, differ, all.rgba.size(), e.ssim, e.psnr);
            EXPECT_GT(fur.count(), 4000); // there is fur to compare
            EXPECT_EQ(differ, 0) << (resting ? "resting" : "bent") << ", beat " << beat;
        }
    }
}

// The tremble with cheaper sines (fur.march_fast_tremble, the presets')
// against sin and cos, on the close tribble on a beat: the same strands.
TEST(FurMarch, FastTrembleStaysOnTheStrands) {
    const RegionError e = against_march_with(close_scene, "fur.march_fast_tremble=0", "fast tremble against sin and cos");
    EXPECT_GE(e.ssim, 0.999); // measured 0.99997 (0.912 with the cosine's quarter turn left out)
    EXPECT_GE(e.psnr, 50.0);  // 70.7 dB (37.0)
}
