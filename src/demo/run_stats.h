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
    std::string context;   // the platform's own description (EGL: version, vendor, device); may be empty
    std::vector<std::string> camera_modes; // in the order visited
    float camera_position[3] = {0, 0, 0};  // where the camera ended
    float camera_yaw = 0, camera_pitch = 0;
    std::uint64_t gl_errors = 0;
    bool gpu_time = false; // the renderer's timer queries are trustworthy
    std::string gpu_time_reason; // why they are not
    // More top-level objects from subsystems ("physics", "audio", ...): each
    // writes its members into the object opened under its name.
    std::vector<std::pair<std::string, std::function<void(JsonWriter&)>>> sections;
};

// Per-frame samples, kept whole up to kMaxSamples; beyond, every other one
// is dropped (and from then on recorded at half rate), so memory stays
// bounded on hour-long runs while the distribution survives.
class SampleLog {
public:
    static constexpr std::size_t kMaxSamples = 1u << 18;
    void add(double x);
    const std::vector<double>& values() const { return values_; }

private:
    std::vector<double> values_;
    std::uint64_t seen_ = 0, stride_ = 1;
};

class RunStats {
public:
    static constexpr std::size_t kMaxSamples = SampleLog::kMaxSamples;

    void add_frame(double wall_ms, const RenderCounters& counters);
    // The same frame's CPU time: the process's (every thread, llvmpipe's
    // rasterizers included) and the frame loop's thread alone.
    void add_cpu(double process_ms, double main_thread_ms);
    void add_gpu(const gl::GpuFrameResult& result);
    std::uint64_t frames() const { return frames_; }

    std::string to_json(const RunInfo& info) const;

private:
    std::uint64_t frames_ = 0;
    SampleLog frame_ms_, gpu_ms_, cpu_ms_, main_thread_cpu_ms_;
    double draw_calls_ = 0, bodies_drawn_ = 0, bodies_culled_ = 0, shells_drawn_ = 0;
    double fragments_ = 0;
    std::uint64_t gpu_frames_ = 0;
};

bool write_text_file(const std::string& path, const std::string& text, std::string* error);

} // namespace tribbles
