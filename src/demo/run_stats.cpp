#include "demo/run_stats.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/json_writer.h"
#include "core/summary_stats.h"

namespace tribbles {

void SampleLog::add(double x) {
    if (seen_++ % stride_ != 0) return;
    if (values_.size() == kMaxSamples) {
        std::size_t kept = 0;
        for (std::size_t i = 0; i < values_.size(); i += 2) values_[kept++] = values_[i];
        values_.resize(kept);
        stride_ *= 2;
    }
    if (values_.capacity() == 0) values_.reserve(kMaxSamples);
    values_.push_back(x);
}

void RunStats::add_frame(double wall_ms, const RenderCounters& c) {
    frame_ms_.add(wall_ms);
    ++frames_;
    draw_calls_ += c.draw_calls;
    bodies_drawn_ += c.bodies_drawn;
    bodies_culled_ += c.bodies_culled;
    shells_drawn_ += c.shells_drawn;
}

void RunStats::add_cpu(double process_ms, double main_thread_ms) {
    cpu_ms_.add(process_ms);
    main_thread_cpu_ms_.add(main_thread_ms);
}

void RunStats::add_gpu(const gl::GpuFrameResult& r) {
    if (!r.valid) return;
    fragments_ += r.fragments;
    if (r.timed) gpu_ms_.add(r.gpu_ms);
    ++gpu_frames_;
}

std::string RunStats::to_json(const RunInfo& info) const {
    const Summary ms = summarize(frame_ms_.values());
    const double n = frames_ ? double(frames_) : 1.0;
    const double g = gpu_frames_ ? double(gpu_frames_) : 1.0;
    JsonWriter j;
    j.begin_object();
    j.value("frames", (long long)frames_);
    j.begin_array("size").value("", info.width).value("", info.height).end_array();
    j.value("seed", (unsigned long long)info.seed);
    j.value("quality", info.quality);
    j.value("renderer", info.renderer);
    j.value("platform", info.platform);
    if (!info.context.empty()) j.value("context", info.context);
    j.begin_object("frame_ms").value("median", ms.median).value("p95", ms.p95).value("max", ms.max)
        .value("mean", ms.mean).end_object();
    const Summary cpu = summarize(cpu_ms_.values()), main = summarize(main_thread_cpu_ms_.values());
    j.begin_object("cpu_ms").value("median", cpu.median).value("mean", cpu.mean)
        .value("main_thread_median", main.median).value("main_thread_mean", main.mean).end_object();
    j.begin_object("render")
        .value("draw_calls", draw_calls_ / n)
        .value("fragments", fragments_ / g)
        .value("shells_drawn", shells_drawn_ / n)
        .value("tribbles_drawn", bodies_drawn_ / n)
        .value("tribbles_culled", bodies_culled_ / n)
        .end_object();
    j.begin_object("camera").begin_array("modes_visited");
    for (const std::string& m : info.camera_modes) j.value("", m);
    j.end_array();
    j.begin_array("position");
    for (float c : info.camera_position) j.value("", double(c));
    j.end_array();
    j.value("yaw", double(info.camera_yaw)).value("pitch", double(info.camera_pitch));
    j.end_object();
    for (const auto& [name, write] : info.sections) {
        j.begin_object(name);
        write(j);
        j.end_object();
    }
    // GPU time per frame from timer queries, or null and the reason.
    if (info.gpu_time && !gpu_ms_.values().empty()) {
        const Summary gpu = summarize(gpu_ms_.values());
        j.begin_object("gpu_ms").value("median", gpu.median).value("p95", gpu.p95).value("max", gpu.max)
            .value("mean", gpu.mean).value("frames", (long long)gpu_ms_.values().size()).end_object();
    } else {
        j.null("gpu_ms").value("gpu_ms_reason", info.gpu_time ? "no timer query result arrived" : info.gpu_time_reason);
    }
    j.value("gl_errors", (long long)info.gl_errors);
    j.end_object();
    return j.str();
}

bool write_text_file(const std::string& path, const std::string& text, std::string* error) {
    // Written to a temporary name and renamed, so a reader never sees half a file.
    const std::string tmp = path + ".tmp";
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) {
        *error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (std::fclose(f) != 0 || !ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
        *error = "cannot write " + path + ": " + std::strerror(errno);
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

} // namespace tribbles
