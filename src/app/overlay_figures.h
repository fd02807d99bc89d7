// What the overlay says about the world: the camera mode, the followed
// tribble and how many tribbles there are.
#pragma once
#include "demo/demo_world.h"
#include "render/frame_view.h"

namespace tribbles {

// Fills those members of *o. The count is the `--tribbles` ones, as
// `--stats` counts them (`physics.tribbles`): the scripted special tribble
// (`physics.scripted`) is a body of the world but not one of them.
void fill_overlay_world(const DemoWorld& world, OverlayView* o);

} // namespace tribbles
