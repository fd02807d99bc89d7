#include "demo/demo_world.h"

#include <algorithm>

#include <glm/ext/matrix_clip_space.hpp>

namespace tribbles {
namespace {

constexpr float kFovY = 1.0472f; // 60 degrees
constexpr float kNear = 0.05f, kFar = 100.0f;

} // namespace

DemoWorldDesc demo_world_desc(const Options& o, const DataPaths& paths) {
    // The project's own track (tools/music_generator).
    constexpr const char* kDefaultTrack = "music/tribble_groove.ogg";
    DemoWorldDesc d;
    d.seed = o.seed;
    d.tribbles = o.tribbles;
    d.camera = o.camera;
    if (!o.no_music) d.music_path = o.music.empty() ? paths.assets() + "/" + kDefaultTrack : o.music;
    d.open_audio_device = !o.headless;
    return d;
}

RendererDesc renderer_desc(const Tunables& t, const std::string& shader_dir, const Room& room) {
    RendererDesc rd;
    rd.shader_dir = shader_dir;
    rd.room = &room;
    rd.fur = t.fur;
    rd.shadow = t.shadow;
    rd.render = t.render;
    return rd;
}

bool DemoWorld::init(const Tunables& t, std::string* error) {
    music_.init(audio::music_desc_from(t.music, desc_.music_path, desc_.open_audio_device));

    clock_ = FixedStepClock(t.physics.hz, t.physics.max_steps);
    PhysicsDesc physics_desc = physics_desc_from(t.physics, desc_.seed, desc_.tribbles, room_);
    physics_desc.keep_clear.push_back(camera_keep_clear(camera_.pose().position, pose_forward(camera_.pose())));
    if (!physics_.init(physics_desc, error)) return false;
    retune(t);
    return true;
}

void DemoWorld::retune(const Tunables& t) {
    camera_.blend_seconds = t.camera.blend_seconds;
    light_.configure(t.light);
}

void DemoWorld::update(double dt, const InputFrame& input, int width, int height, FrameView* view) {
    const int steps = clock_.advance(dt);
    most_steps_in_a_frame_ = std::max(most_steps_in_a_frame_, steps);
    // The beat the listener hears now; strong beats make the tribbles jump harder.
    music_.update(dt);
    physics_.set_beat_energy(music_.beat());
    for (int i = 0; i < steps; ++i) physics_.step();
    view->time = clock_.sim_time() + clock_.alpha() * clock_.step_seconds();
    physics_.interpolate(clock_.alpha(), &view->bodies);

    // Every mode runs on the demo clock; the mouse only moves while captured
    // (the platform reports no movement otherwise).
    const CameraWorld camera_world{view->time, &view->bodies};
    if (has_requested_mode_) camera_.set_mode(requested_mode_, camera_world);
    has_requested_mode_ = false;
    camera_.update(input, camera_world, dt);

    // Size and projection follow the framebuffer every frame, so a resize or
    // fullscreen switch needs nothing else.
    view->width = width;
    view->height = height;
    view->view = camera_.view_matrix();
    const float aspect = height > 0 ? float(width) / float(height) : 1.0f;
    view->projection = glm::perspective(kFovY, aspect, kNear, kFar);
    view->eye = camera_.pose().position;
    const LightSample sun = light_.at(view->time);
    view->light_direction = sun.direction;
    view->light_marker = sun.marker;
    view->light_color = sun.color;
    view->ambient_color = sun.ambient;
    view->beat = music_.beat();
}

void DemoWorld::add_stats_sections(RunInfo* info, const FrameView* last_view) const {
    info->sections.push_back({"audio", [this](JsonWriter& j) { music_.write_stats(j); }});
    info->sections.push_back({"physics", [this](JsonWriter& j) {
        physics_.write_stats(j);
        j.value("dropped_s", clock_.dropped_seconds());
        j.value("max_steps_per_frame", most_steps_in_a_frame_);
    }});
    info->sections.push_back({"light", [this, last_view](JsonWriter& j) {
        j.begin_array("direction");
        for (int i = 0; i < 3; ++i) j.value("", double(last_view->light_direction[i]));
        j.end_array();
        j.value("pinned", light_.desc().pinned).value("loops_per_minute", light_.desc().loops_per_minute);
    }});
}

} // namespace tribbles
