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
    // `assignments`: "NAME=VALUE" tunables on top of the `high` preset.
    RenderHarness(int width, int height, std::initializer_list<const char*> assignments = {});
    bool ok() const { return ok_; }
    const std::string& error() const { return error_; }
    Settings& settings() { return settings_; }

    // A view from `eye` toward `target` with the given light direction.
    FrameView view(glm::vec3 eye, glm::vec3 target, glm::vec3 light_direction) const;
    Image render(const FrameView& view, RenderCounters* counters = nullptr);

private:
    int width_, height_;
    Settings settings_;
    Room room_;
    std::unique_ptr<Platform> platform_;
    Renderer renderer_;
    bool ok_ = false;
    std::string error_;
};

// Compares with tests/golden/<name>.png under the suite's tolerance (see
// tests/golden/CMakeLists.txt); with TRIBBLES_UPDATE_GOLDENS=1 in the
// environment it rewrites the golden instead. On failure writes actual and
// diff images next to the test binary and returns a message naming them.
bool matches_golden(const Image& image, const std::string& name, std::string* message);

// A tribble at `position` for these scenes.
BodyInstance tribble(glm::vec3 position, float radius, glm::vec3 color, std::uint32_t id = 1);

} // namespace tribbles::test
