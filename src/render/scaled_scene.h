// A frame's scene drawn at a render scale: the scene's passes into a
// ScaledTarget, upsampled to the view's size. One place for the app
// (AutoHost), the benchmark and the render probe, so all three time and
// show the same thing.
#pragma once
#include "render/frame_view.h"
#include "render/renderer.h"
#include "render/scaled_target.h"

namespace tribbles {

// Draws `view`'s scene at `scale` of its size through `target`, upsampled to
// the view's size, the overlay hidden (at scale 1: renderer.draw as is).
// True when it drew scaled: the caller draws the overlay after, at full size.
bool draw_scene_scaled(Renderer& renderer, ScaledTarget& target, FrameView& view, float scale,
                       RenderCounters* counters);

} // namespace tribbles
