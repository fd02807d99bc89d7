#include "app/overlay_figures.h"

namespace tribbles {

void fill_overlay_world(const DemoWorld& world, OverlayView* o) {
    const CameraRig& camera = world.camera();
    o->camera_mode = camera_mode_name(camera.mode());
    o->follow_target = camera.mode() == CameraMode::Follow && camera.follow().has_target
                           ? int(camera.follow().target_id) : -1;
    o->tribbles = world.physics().tribble_count();
}

} // namespace tribbles
