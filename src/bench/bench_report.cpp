#include "bench/bench_report.h"

#include <algorithm>
#include <cstdio>

namespace tribbles {
namespace {

const RowResult* find_row(const RenderBenchResult& r, const std::string& name) {
    for (const RowResult& row : r.rows)
        if (row.spec.name == name) return &row;
    return nullptr;
}

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
    return buf;
}

double x_fill_floor(double ms, double fragments, const FillRate& rate) {
    const double floor = fill_floor_ms(fragments, rate);
    return floor > 0 ? ms / floor : 0;
}

std::string fill_rate_line(const FillRate& f, int width, int height) {
    return format("\nfill rate: %.0f M fragments/s (median of %.0f rounds of ", f.fragments_per_second / 1e6,
                  double(f.round_ms.size())) +
           format("%.0f full-screen %.0fx%.0f quads, one texture fetch, the fur's blend and depth state)\n", double(f.quads),
                  double(width), double(height));
}

std::string pass_split_line(const std::string& name, const PassTimes& p) {
    const double total = p.shadow_ms + p.opaque_ms + p.fur_ms + p.overlay_ms;
    if (total <= 0) return "";
    return "where " + name + "'s time goes (medians, overlay shown): " +
           format("shadow %.1f ms (%.0f%%), ", p.shadow_ms, 100 * p.shadow_ms / total) +
           format("opaque %.1f ms (%.0f%%), ", p.opaque_ms, 100 * p.opaque_ms / total) +
           format("fur %.1f ms (%.0f%%), ", p.fur_ms, 100 * p.fur_ms / total) +
           format("overlay %.2f ms (%.1f%%)\n", p.overlay_ms, 100 * p.overlay_ms / total);
}

void write_passes(JsonWriter& j, const char* key, const PassTimes& p) {
    j.begin_object(key)
        .value("shadow", p.shadow_ms)
        .value("opaque", p.opaque_ms)
        .value("fur", p.fur_ms)
        .value("overlay", p.overlay_ms)
        .end_object();
}

void write_numbers(JsonWriter& j, const char* key, const std::vector<double>& v) {
    j.begin_array(key);
    for (double x : v) j.value("", x);
    j.end_array();
}

// One element of "rows": the row's figures, its settings and its per-frame series.
void write_row(JsonWriter& j, const RowResult& row, const FillRate& fill_rate) {
    j.begin_object()
        .value("name", row.spec.name)
        .value("group", row_group_name(row.spec.group))
        .value("what", row.spec.what)
        .value("quality", quality_name(row.spec.quality))
        .value("ms_median", row.ms_summary.median)
        .value("ms_p95", row.ms_summary.p95);
    if (row.gpu_ms_median >= 0) j.value("gpu_ms_median", row.gpu_ms_median).value("gpu_ms_p95", row.gpu_ms_p95);
    else j.null("gpu_ms_median").null("gpu_ms_p95");
    j.value("fragments", row.fragments_mean)
        .value("draw_calls", row.draw_calls)
        .value("shells", row.shells)
        .value("psnr_min", row.err.psnr_min)
        .value("psnr_mean", row.err.psnr_mean)
        .value("ssim_min", row.err.ssim_min)
        .value("ssim_mean", row.err.ssim_mean)
        .value("fur_ssim_min", row.err.fur_ssim_min)
        .value("fur_ssim_mean", row.err.fur_ssim_mean)
        .value("fur_psnr_min", row.err.fur_psnr_min)
        .value("fur_psnr_mean", row.err.fur_psnr_mean)
        .value("fur_pixels", row.err.fur_pixels)
        .value("shadow_ssim_mean", row.err.shadow_ssim_mean)
        .value("shadow_pixels", row.err.shadow_pixels)
        .value("fill_floor_ms", fill_floor_ms(row.fragments_mean, fill_rate))
        .value("x_fill_floor", x_fill_floor(row.ms_summary.median, row.fragments_mean, fill_rate));
    if (row.has_passes) write_passes(j, "passes_ms", row.passes);
    else j.null("passes_ms");
    if (row.butteraugli_frames) {
        j.value("butteraugli_max", row.butteraugli_max)
            .value("butteraugli_mean", row.butteraugli_mean)
            .value("butteraugli_frames", row.butteraugli_frames);
    } else {
        j.null("butteraugli_max").null("butteraugli_mean");
    }
    j.begin_object("settings");
    for (const auto& [name, value] : row.changed) j.value(name, value);
    j.end_object();
    write_numbers(j, "ms_frames", row.ms);
    write_numbers(j, "psnr_frames", row.error.psnr);
    write_numbers(j, "ssim_frames", row.error.ssim);
    write_numbers(j, "fur_ssim_frames", row.error.fur_ssim);
    write_numbers(j, "shadow_ssim_frames", row.error.shadow_ssim);
    j.end_object();
}

} // namespace

std::string render_bench_table(const RenderBenchResult& r) {
    const RowResult* naive = find_row(r, "naive");
    const double ref_ms = r.rows.empty() ? 0 : r.rows[0].ms_summary.median;
    std::string t = "| row | ms median | ms p95 | x faster than reference | x faster than naive | "
                    "fragments (M) | draw calls | shells | PSNR min / mean (dB) | SSIM min / mean | "
                    "fur SSIM min / mean | fur PSNR min / mean (dB) | fur px | shadow SSIM | butteraugli max / mean | "
                    "fill floor (ms) | x fill floor |\n"
                    "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const RowResult& row : r.rows) {
        const double ms = row.ms_summary.median;
        const ErrorSummary& e = row.err;
        t += "| " + row.spec.name + " | " + format("%.1f | %.1f | ", ms, row.ms_summary.p95) +
             format("%.2f | %.2f | ", ref_ms / ms, naive ? naive->ms_summary.median / ms : 0) +
             format("%.2f | %.0f | %.0f | ", row.fragments_mean / 1e6, row.draw_calls, row.shells) +
             format("%.1f / %.1f | %.4f / %.4f | ", e.psnr_min, e.psnr_mean, e.ssim_min, e.ssim_mean) +
             format("%.4f / %.4f | %.1f / %.1f | ", e.fur_ssim_min, e.fur_ssim_mean, e.fur_psnr_min, e.fur_psnr_mean) +
             format("%.0f | %.4f | ", e.fur_pixels, e.shadow_ssim_mean) +
             (row.butteraugli_frames ? format("%.2f / %.2f | ", row.butteraugli_max, row.butteraugli_mean) : "- | ") +
             format("%.1f | %.2f |\n", fill_floor_ms(row.fragments_mean, r.fill_rate),
                    x_fill_floor(row.ms_summary.median, row.fragments_mean, r.fill_rate));
    }
    t += fill_rate_line(r.fill_rate, r.width, r.height);
    for (const RowResult& row : r.rows)
        if (row.has_passes) t += pass_split_line(row.spec.name, row.passes);
    if (r.gpu_timed) {
        const PassTimes& g = r.high_passes_gpu;
        t += format("GPU time of high by pass (medians): shadow %.2f ms, opaque %.2f ms, fur %.2f ms, ", g.shadow_ms,
                    g.opaque_ms, g.fur_ms) +
             format("overlay %.2f ms\n", g.overlay_ms);
        for (const RowResult& row : r.rows)
            if (row.gpu_ms_median >= 0)
                t += "GPU ms " + row.spec.name + format(": median %.2f, p95 %.2f\n", row.gpu_ms_median, row.gpu_ms_p95);
    } else {
        t += "GPU time: not measured (" + r.gpu_reason + ")\n";
    }
    const ShadowCacheResult& c = r.shadow_cache;
    t += format("shadow cache on a still frame: %.1f ms on, %.1f ms off", c.ms_on, c.ms_off) +
         format(" (map rendered %.0f times in %.0f frames)\n", double(c.renders_on), double(c.frames));
    const StaticCacheResult& k = r.static_cache;
    t += format("kept walls under a still light and camera, tribbles moving: frame %.1f ms on, %.1f ms off; ", k.ms_on,
                k.ms_off) +
         format("shadow pass %.2f ms on, %.2f ms off (walls kept in %.0f of %.0f renders)\n", k.shadow_ms_on,
                k.shadow_ms_off, double(k.kept), double(k.renders));
    return t;
}

void write_render_bench(JsonWriter& j, const RenderBenchResult& r) {
    j.begin_object("render")
        .value("renderer", r.renderer)
        .value("width", r.width)
        .value("height", r.height)
        .value("frames", r.frames)
        .value("scored_frames", r.scored_frames)
        .value("flight_seconds", r.flight_seconds)
        .value("timing", "CPU wall time of draw + glFinish per frame");
    if (r.gpu_timed) j.value("gpu_timing", "GL_TIME_ELAPSED per frame, GL_TIMESTAMP between passes (ring of queries)");
    else j.value("gpu_timing", "none: " + r.gpu_reason);
    const FillRate& f = r.fill_rate;
    j.begin_object("fill_rate")
        .value("fragments_per_second", f.fragments_per_second)
        .value("quads_per_round", f.quads)
        .value("fragments_per_round", f.fragments_per_round)
        .value("passed_fraction", f.passed_fraction)
        .value("what", "full-screen quads, one texture fetch, depth test less-or-equal without writes (depth cleared "
                       "to the far plane first), over blending; fragments counted as the rows' are; "
                       "median of the rounds, half before the frames and half after");
    write_numbers(j, "round_ms", f.round_ms);
    write_numbers(j, "round_cpu_ms", f.round_cpu_ms);
    j.end_object();
    write_passes(j, "high_passes_ms", r.high_passes);
    if (r.gpu_timed) {
        write_passes(j, "high_passes_gpu_ms", r.high_passes_gpu);
    } else {
        j.null("high_passes_gpu_ms");
    }
    j.begin_object("shadow_cache_still_frame")
        .value("ms_on", r.shadow_cache.ms_on)
        .value("ms_off", r.shadow_cache.ms_off)
        .value("renders_on", (unsigned long long)r.shadow_cache.renders_on)
        .value("frames", r.shadow_cache.frames)
        .end_object();
    const StaticCacheResult& k = r.static_cache;
    j.begin_object("static_cache_still_light")
        .value("ms_on", k.ms_on)
        .value("ms_off", k.ms_off)
        .value("shadow_ms_on", k.shadow_ms_on)
        .value("shadow_ms_off", k.shadow_ms_off)
        .value("kept", (unsigned long long)k.kept)
        .value("renders", (unsigned long long)k.renders)
        .value("frames", k.frames)
        .end_object();
    j.end_object();

    j.begin_array("rows");
    for (const RowResult& row : r.rows) write_row(j, row, r.fill_rate);
    j.end_array();
}

std::vector<PlotPoint> render_bench_points(const RenderBenchResult& r, bool fur_region) {
    std::vector<PlotPoint> points;
    // Sweeps and savings crowd around high: only the front among them is named.
    for (const RowResult& row : r.rows)
        points.push_back({row.spec.name, row.ms_summary.median, fur_region ? row.err.fur_ssim_mean : row.err.ssim_mean,
                          row.spec.group != RowGroup::Sweep && row.spec.group != RowGroup::Saving});
    return points;
}

Image render_bench_plot(const RenderBenchResult& r, const std::string& title) {
    PlotDesc pd;
    pd.title = title + ": on the fur's pixels";
    pd.y_label = "fur-region SSIM vs reference (mean)";
    const Image fur = plot_points(render_bench_points(r, true), pd);
    pd.title = title + ": the whole frame";
    pd.y_label = "whole-frame SSIM vs reference (mean)";
    const Image whole = plot_points(render_bench_points(r, false), pd);
    // Fur region on top: it is the yardstick the presets were chosen by.
    Image out(fur.width, fur.height + whole.height);
    std::copy(fur.rgba.begin(), fur.rgba.end(), out.rgba.begin());
    std::copy(whole.rgba.begin(), whole.rgba.end(), out.rgba.begin() + std::ptrdiff_t(fur.rgba.size()));
    return out;
}

} // namespace tribbles
