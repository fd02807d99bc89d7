#include "render_harness.h"

#include <cstdlib>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "demo/demo_world.h"
#include "core/image_compare.h"

namespace tribbles::test {

namespace {
bool g_update_goldens = false;
} // namespace

void set_update_goldens(bool on) { g_update_goldens = on; }

RenderHarness::RenderHarness(int width, int height, std::initializer_list<const char*> assignments, bool overlay,
                             bool mark_coverage)
    : width_(width), height_(height), mark_coverage_(mark_coverage) {
    for (const char* a : assignments)
        if (!settings_.set_assignment(a, &error_)) return;
    settings_.apply_quality(Quality::High);
    PlatformDesc desc;
    desc.width = width;
    desc.height = height;
    platform_ = create_headless_platform(desc, &error_);
    if (!platform_) return;
    RendererDesc rd = renderer_desc(settings_.values(), std::string(TRIBBLES_SOURCE_DIR) + "/shaders", room_);
    rd.wait_for_counters = true;
    rd.mark_coverage = mark_coverage;
    rd.overlay = overlay;
    ok_ = renderer_.init(rd, &error_);
}

FrameView RenderHarness::view(glm::vec3 eye, glm::vec3 target, glm::vec3 light_direction) const {
    FrameView v;
    v.width = width_;
    v.height = height_;
    v.eye = eye;
    v.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    v.projection = glm::perspective(glm::radians(50.0f), float(width_) / float(height_), 0.05f, 100.0f);
    v.light_direction = glm::normalize(light_direction);
    v.light_color = glm::vec3(1.7f, 1.6f, 1.45f);
    v.ambient_color = glm::vec3(0.16f, 0.18f, 0.24f);
    return v;
}

Image RenderHarness::render(const FrameView& view, RenderCounters* counters) {
    RenderCounters local;
    renderer_.draw(view, counters ? counters : &local);
    if (mark_coverage_) renderer_.read_coverage(width_, height_, &coverage_);
    Image image;
    platform_->read_pixels(&image);
    platform_->present();
    renderer_.collect_counters();
    return image;
}

bool matches_golden(const Image& image, const std::string& name, std::string* message) {
    const std::string golden = std::string(TRIBBLES_SOURCE_DIR) + "/tests/golden/" + name + ".png";
    std::string error;
    if (g_update_goldens) {
        if (!write_png(golden, image, &error)) return *message = error, false;
        return true;
    }
    Image expected;
    if (!read_png(golden, &expected, &error)) {
        *message = error + " (regenerate with `cmake --build build --target update-goldens`)";
        return false;
    }
    if (expected.width != image.width || expected.height != image.height) {
        *message = name + ": size differs from its golden image";
        return false;
    }
    // The suite's tolerance: PSNR >= 40 dB, at most 0.1% of pixels off by more than 8/255.
    const ImageDifference d = compare_images(expected, image, 8);
    if (d.psnr_db >= 40.0 && d.fraction_off <= 0.001) return true;
    const std::string actual = name + ".actual.png", diff = name + ".diff.png";
    write_png(actual, image, &error);
    write_png(diff, d.diff, &error);
    *message = name + ": PSNR " + std::to_string(d.psnr_db) + " dB, " + std::to_string(d.fraction_off * 100) +
               "% pixels off; wrote " + actual + " and " + diff;
    return false;
}

BodyInstance tribble(glm::vec3 position, float radius, glm::vec3 color, std::uint32_t id) {
    BodyInstance b{position, radius, glm::quat(1, 0, 0, 0), color};
    b.id = id;
    return b;
}

} // namespace tribbles::test
