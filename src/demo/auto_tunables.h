// The knobs of --quality auto (auto.*) and the scene's render scale
// (render.scale). auto.* are the same at every preset: auto moves the
// preset, so its own knobs must not move with it. render.scale differs
// (low draws its scene smaller), but auto puts its level's scale in after
// the preset's.
#pragma once
#include "core/tunable.h"

namespace tribbles {

struct AutoTunables {
    float fps = 30;              // auto.fps: the frame rate auto holds
    float min_scale = 0.35f;     // auto.min_scale: the smallest render scale auto goes to
    float headless_fill = 50;    // auto.headless_fill: modelled M fragments/s (headless auto)
    float scale = 1;             // render.scale: the scene's size as a fraction of the window's
    int scale_min_height = 360;  // render.scale_min_height: without auto, the scene is never shorter (pixels)
};

const TunableTable<AutoTunables>& auto_tunable_table();

} // namespace tribbles
