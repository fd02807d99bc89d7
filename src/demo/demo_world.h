// The world the demo shows, without GL: Bullet physics, the music's beat, the
// travelling light and the camera rig, advanced together on one fixed-step
// clock and turned into a FrameView each frame. The app (window or headless)
// and the benchmark both run it, so both see exactly the same frames.
#pragma once
#include <cstdint>
#include <string>

#include "demo/options.h"
#include "demo/run_stats.h"
#include "audio/music.h"
#include "camera/camera_rig.h"
#include "core/data_paths.h"
#include "core/fixed_step_clock.h"
#include "demo/tunables.h"
#include "light/light_path.h"
#include "physics/physics_world.h"
#include "render/frame_view.h"
#include "render/renderer.h"
#include "scene/room.h"

namespace tribbles {

struct DemoWorldDesc {
    std::uint64_t seed = 1;
    int tribbles = 24;
    CameraMode camera = CameraMode::Free;
    std::string music_path;        // empty: silent
    bool open_audio_device = false; // false: the beat follows the demo clock (reproducible)
};

// The world the command line asks for; the project's own track plays when no
// --music is given. Headless beats follow the virtual clock: reproducible.
DemoWorldDesc demo_world_desc(const Options& options, const DataPaths& paths);

// The renderer's desc for these tunables (fur, shadow, render) and room.
RendererDesc renderer_desc(const Tunables& tunables, const std::string& shader_dir, const Room& room);

class DemoWorld {
public:
    explicit DemoWorld(const DemoWorldDesc& desc) : desc_(desc), camera_(room_, desc.camera) {}

    bool init(const Tunables& tunables, std::string* error);
    // Advances the demo by dt seconds (real or virtual) and fills *view for a
    // width x height framebuffer: bodies, camera, light, beat (not the overlay).
    void update(double dt, const InputFrame& input, int width, int height, FrameView* view);
    // The tweak panel changed tunables the light path or the camera rig read:
    // they take the new values at once (the rest of the world keeps its own).
    void retune(const Tunables& t);
    // The tweak panel's camera choice: the next update switches, as M would.
    void request_camera_mode(CameraMode mode) { requested_mode_ = mode; has_requested_mode_ = true; }
    // The "physics", "audio" and "light" sections of --stats.
    void add_stats_sections(RunInfo* info, const FrameView* last_view) const;

    const Room& room() const { return room_; }
    const CameraRig& camera() const { return camera_; }
    int body_count() const { return physics_.body_count(); }
    bool music_finished() const { return music_.finished(); }
    const audio::Music& music() const { return music_; } // recordings take its track; the panel its beat and tempo
    const PhysicsWorld& physics() const { return physics_; } // the soak test reads its counters

private:
    DemoWorldDesc desc_;
    Room room_;
    PhysicsWorld physics_;
    CameraRig camera_;
    LightPath light_;
    audio::Music music_;
    FixedStepClock clock_{double(PhysicsTunables{}.hz), PhysicsTunables{}.max_steps};
    int most_steps_in_a_frame_ = 0;
    CameraMode requested_mode_ = CameraMode::Free;
    bool has_requested_mode_ = false;
};

} // namespace tribbles
