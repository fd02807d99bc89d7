// What a run measured, gathered frame by frame and written as the --stats
// JSON (its keys: docs/design.md) when the run ends, however it ends.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/json_writer.h"
#include "gfx/gpu_counters.h"
#include "render/frame_view.h"

namespace tribbles {

struct RunInfo {
    int width = 0, height = 0;
    std::uint64_t seed = 0;
    std::string quality, renderer, platform;
    std::vector<std::string> camera_modes; // in the order visited
    float camera_position[3] = {0, 0, 0};  // where the camera ended
    float camera_yaw = 0, camera_pitch = 0;
    std::uint64_t gl_errors = 0;
    bool gpu_time = false; // the renderer's timer queries are trustworthy
    // More top-level objects from subsystems ("physics", "audio", ...): each
    // writes its members into the object opened under its name.
    std::vector<std::pair<std::string, std::function<void(JsonWriter&)>>> sections;
};

class RunStats {
public:
    // Frame times are kept whole up to this many; beyond, every other one is
    // dropped (and from then on recorded at half rate), so memory stays bounded
    // on hour-long runs while the distribution survives.
    static constexpr std::size_t kMaxSamples = 1u << 18;

    void add_frame(double cpu_ms, const RenderCounters& counters);
    void add_gpu(const gl::GpuFrameResult& result);
    std::uint64_t frames() const { return frames_; }

    std::string to_json(const RunInfo& info) const;

private:
    std::uint64_t frames_ = 0;
    std::vector<double> frame_ms_;
    std::uint64_t stride_ = 1;
    double draw_calls_ = 0, bodies_drawn_ = 0, bodies_culled_ = 0, shells_drawn_ = 0;
    double fragments_ = 0, gpu_ms_ = 0;
    std::uint64_t gpu_frames_ = 0;
};

bool write_text_file(const std::string& path, const std::string& text, std::string* error);

} // namespace tribbles
