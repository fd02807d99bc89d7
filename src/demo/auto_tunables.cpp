#include "demo/auto_tunables.h"

namespace tribbles {

const TunableTable<AutoTunables>& auto_tunable_table() {
    using T = AutoTunables;
    static const TunableTable<T> table = {
        // member         name                  min    max    low   med   ref
        {&T::fps,         "auto.fps",           5,     240,   {30,  30,   30},
         "--quality auto: the frame rate it holds by moving the render scale and the preset"},
        // Below low at 0.5 (640x360 in a 720p window, ~88 ms a frame on
        // llvmpipe with 2 cores) two more rungs: 0.42 and 0.35 (docs/auto.md).
        {&T::min_scale,   "auto.min_scale",     0.25,  1,     {0.35, 0.35, 0.35},
         "--quality auto: the smallest render scale it goes to (1: it only moves the preset)"},
        {&T::headless_fill, "auto.headless_fill", 1,   100000, {50, 50,   50},
         "--headless --quality auto: a frame is taken to cost its fragments at this many million per second "
         "(a model, so the run stays deterministic)"},
        // Low draws the whole scene at 0.6 (432 lines in a 720p window), its
        // fur at the scene's resolution (fur.scale 1): cheaper than the room at
        // full size and the fur alone reduced, for the same fur-region error
        // (docs/auto.md, Low's render scale).
        {&T::scale,       "render.scale",       0.25,  1,     {0.6, 1,    1},
         "the scene's resolution as a fraction of the window's, upsampled with a linear filter (the overlay "
         "stays sharp); --quality auto moves it unless it is --set"},
        {&T::scale_min_height, "render.scale_min_height", 1, 4320, {360, 360, 360},
         "without --quality auto: the scaled scene is never shorter than this (or the window): small windows "
         "keep their full resolution"},
    };
    return table;
}

} // namespace tribbles
