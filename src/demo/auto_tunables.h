// The knobs of --quality auto (auto.*) and the scene's render scale
// (render.scale). Defaults are the same at every preset: auto moves the
// preset, so its own knobs must not move with it.
#pragma once
#include "core/tunable.h"

namespace tribbles {

struct AutoTunables {
    float fps = 30;              // auto.fps: the frame rate auto holds
    float min_scale = 0.35f;     // auto.min_scale: the smallest render scale auto goes to
    float headless_fill = 50;    // auto.headless_fill: modelled M fragments/s (headless auto)
    float scale = 1;             // render.scale: the scene's size as a fraction of the window's
};

const TunableTable<AutoTunables>& auto_tunable_table();

} // namespace tribbles
