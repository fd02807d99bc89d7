// The last few seconds of frames for the tweak panel's graphs: frame time,
// its split over the passes and fragments drawn, in a fixed ring (no
// allocation after the first frame), oldest first. No GL, no ImGui.
#pragma once
#include <array>
#include <cstddef>

namespace tribbles {

struct FrameSample {
    double end_s = 0;     // platform clock when the frame finished
    float frame_ms = 0;   // the frame's own work (CPU wall time)
    float shadow_ms = 0, opaque_ms = 0, fur_ms = 0, overlay_ms = 0; // 0 while passes are not timed
    float fragments = -1; // fragment shader invocations; -1: not known (yet)
};

class FrameHistory {
public:
    static constexpr std::size_t kCapacity = 1024; // 4 s at 256 fps; slower frames keep more seconds
    static constexpr double kSeconds = 4;          // how far back the graphs look

    void add(const FrameSample& s);
    // Samples within kSeconds of the newest one, oldest first: at(0) .. at(size()-1).
    std::size_t size() const { return in_window_; }
    const FrameSample& at(std::size_t i) const;

    // Means over size() samples (fragments over the samples that know them; -1: none).
    FrameSample mean() const;
    float max_frame_ms() const;

private:
    const FrameSample& at_raw(std::size_t i) const; // i-th of the stored ones, oldest first
    std::array<FrameSample, kCapacity> ring_{};
    std::size_t next_ = 0, stored_ = 0, in_window_ = 0;
};

} // namespace tribbles
