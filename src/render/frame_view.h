// Everything the renderer needs to know about one frame, filled by the update
// phase (simulation, camera, light) and only read by the draw phase.
#pragma once
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/body_instance.h"
#include "scene/gravity.h"

namespace tribbles {

// One row of the key help: "keys" and what they do (the app owns the table).
struct HelpLine {
    const char* keys;
    const char* does;
};

// What the overlay shows (render/overlay_pass.h); filled by the app.
struct OverlayView {
    bool visible = false;          // draw the overlay at all
    bool help = false;             // the key help panel
    float frame_ms = 0, fps = 0;   // averaged over a fraction of a second
    const char* camera_mode = "";  // "free", "flight", "follow"
    int follow_target = -1;        // id of the followed tribble; -1: none
    int tribbles = 0;
    bool mouse_captured = true;
    bool auto_quality = false;     // --quality auto is on: the status shows its preset and scale
    const char* preset = "";       // the preset drawn now
    float render_scale = 1;        // the scene's size as a fraction of the window's
    const HelpLine* help_lines = nullptr;
    int help_count = 0;
};

struct FrameView {
    int width = 0, height = 0; // framebuffer pixels
    glm::mat4 view{1}, projection{1};
    glm::vec3 eye{0};
    glm::vec3 light_direction{0, 1, 0}; // unit vector from surfaces toward the light
    glm::vec3 light_marker{0, 8, 0};    // world position of the light's visible marker
    glm::vec3 light_color{1};
    glm::vec3 ambient_color{0.1f};
    double time = 0;                    // demo clock, seconds
    float beat = 0;                     // music's beat energy, 0..1
    glm::vec3 gravity{0, -float(kGravity), 0}; // world gravity (the fur sags along it)
    std::vector<BodyInstance> bodies;   // reused every frame (no reallocation)
    OverlayView overlay;
};

// What the renderer did, for --stats and the overlay.
struct RenderCounters {
    int draw_calls = 0;
    int bodies_drawn = 0;
    int bodies_culled = 0;
    int shells_drawn = 0; // fur shell instances in the main pass
};

} // namespace tribbles
