// Renders hand-made frames in-process through the real renderer on an OSMesa
// context: a test places the camera, the light and the tribbles exactly
// (a close-up, a fast tribble, a beat) instead of steering the whole demo.
#pragma once
#include <memory>
#include <string>

#include "core/image.h"
#include "demo/tunables.h"
#include "platform/platform.h"
#include "render/renderer.h"
#include "scene/room.h"

namespace tribbles::test {

class RenderHarness {
public:
    // `assignments`: "NAME=VALUE" tunables on top of the `high` preset;
    // `overlay`: build the overlay pass (a view may show it); `mark_coverage`:
    // the coverage marks (off: the stencil is the passes' own, as in the app).
    RenderHarness(int width, int height, std::initializer_list<const char*> assignments = {}, bool overlay = false,
                  bool mark_coverage = true);
    bool ok() const { return ok_; }
    const std::string& error() const { return error_; }
    Settings& settings() { return settings_; }

    // A view from `eye` toward `target` with the given light direction.
    FrameView view(glm::vec3 eye, glm::vec3 target, glm::vec3 light_direction) const;
    Image render(const FrameView& view, RenderCounters* counters = nullptr);
    // The pixels tribbles (cores and fur) cover in the last render, 1 or 0,
    // row 0 at the top (render/coverage_pass.h).
    const std::vector<std::uint8_t>& coverage() const { return coverage_; }

private:
    int width_, height_;
    Settings settings_;
    Room room_;
    std::unique_ptr<Platform> platform_;
    Renderer renderer_;
    std::vector<std::uint8_t> coverage_;
    bool mark_coverage_ = true;
    bool ok_ = false;
    std::string error_;
};

// Compares with tests/golden/<name>.png under the suite's tolerance (see
// tests/golden/CMakeLists.txt). On failure writes actual and diff images
// next to the test binary and returns a message naming them. When the
// binary runs with --update-goldens (only the update-goldens target passes
// it; ctest never does) it rewrites the golden instead.
bool matches_golden(const Image& image, const std::string& name, std::string* message);
void set_update_goldens(bool on);

// A tribble at `position` for these scenes.
BodyInstance tribble(glm::vec3 position, float radius, glm::vec3 color, std::uint32_t id = 1);

} // namespace tribbles::test
