// The frames a recording receives: their size and rate. One value carried
// from the recorder through the video file to its encoder.
#pragma once

namespace tribbles::record {

struct FrameFormat {
    int width = 0, height = 0; // pixels
    double fps = 60;
};

} // namespace tribbles::record
