// The tweak panel's graphs of the last few seconds (ImGui draw list, no GL):
// a bar per frame, stacked by pass (shadow, opaque, fur, overlay and panel,
// then the rest of the frame's work), with the means as a legend; and the
// fragments per frame as a line.
#pragma once
#include "ui/frame_history.h"

namespace tribbles {

void frame_time_graph(const FrameHistory& history, float height, bool passes_timed);
void fragments_graph(const FrameHistory& history, float height);

} // namespace tribbles
