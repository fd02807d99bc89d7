#include "bench/bench_command.h"

#include <sys/stat.h>

#include <cstdio>

#include "demo/demo_world.h"
#include "audio/bench/music_bench.h"
#include "bench/bench_report.h"
#include "bench/perceptual.h"
#include "bench/plot.h"
#include "bench/render_bench.h"
#include "core/json_writer.h"
#include "physics/physics_bench.h"

namespace tribbles {
namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "tribbles: %s\n", message.c_str());
    return 1;
}

void frame_progress(int frame, int frames) {
    std::fprintf(stderr, "\rbench: frame %d/%d", frame, frames);
    if (frame == frames) std::fputc('\n', stderr);
}

void line_progress(const char* line) { std::fprintf(stderr, "bench: physics %s\n", line); }

bool write_text(const std::string& path, const std::string& text, std::string* error) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f || std::fputs(text.c_str(), f) < 0 || std::fclose(f) != 0) {
        *error = "cannot write " + path;
        return false;
    }
    return true;
}

} // namespace

int run_bench_command(const Options& options, const Settings& settings, const DataPaths& paths) {
    std::string error;
    const std::string& dir = options.bench_out;
    // Everything that can fail is checked before minutes of rendering.
    if (!is_directory(dir) && ::mkdir(dir.c_str(), 0777) != 0) return fail("cannot create the --out directory " + dir);
    const std::string json_path = dir + "/bench.json", png_path = dir + "/bench.png";
    if (!can_create_file(json_path, &error) || !can_create_file(png_path, &error)) return fail(error);

    RenderBenchDesc rd;
    rd.width = options.size_given ? options.width : kBenchWidth;
    rd.height = options.size_given ? options.height : kBenchHeight;
    rd.frames = options.frames ? int(*options.frames) : kBenchFrames;
    rd.scored_frames = settings.values().bench.scored_frames;
    rd.seed = options.seed;
    rd.tribbles = options.tribbles;
    rd.music_path = demo_world_desc(options, paths).music_path;
    rd.assignments = options.assignments;
    rd.shader_dir = paths.shaders();
    rd.headless_api = options.headless_api;
    rd.progress = frame_progress;
    if (butteraugli_available()) {
        rd.frames_dir = dir + "/frames";
        if (!is_directory(rd.frames_dir) && ::mkdir(rd.frames_dir.c_str(), 0777) != 0)
            return fail("cannot create " + rd.frames_dir);
    } else {
        std::fprintf(stderr, "bench: no butteraugli on the PATH: no perceptual score\n");
    }
    RenderBenchResult render;
    if (!run_render_bench(rd, &render, &error)) return fail(error);
    std::printf("render: %s, %dx%d, %d frames over one %.1f s flight, %d of them scored against the reference\n\n",
                render.renderer.c_str(), render.width, render.height, render.frames, render.flight_seconds,
                render.scored_frames);
    std::fputs(render_bench_table(render).c_str(), stdout);
    std::fflush(stdout);

    JsonWriter j;
    j.begin_object();
    write_render_bench(j, render);
    if (settings.values().bench.physics) {
        const PhysicsBenchResult physics = run_physics_bench(PhysicsBenchOptions{}, line_progress);
        std::printf("\n%s", format_physics_bench(physics).c_str());
        j.begin_object("physics");
        write_physics_bench(j, physics);
        j.end_object();
    }
    if (settings.values().bench.music) {
        audio::MusicBenchDesc md;
        if (!rd.music_path.empty()) md.ogg_files.push_back(rd.music_path);
        md.work_dir = dir;
        std::fprintf(stderr, "bench: music...\n");
        const audio::MusicBenchResult music = audio::run_music_bench(md);
        std::printf("\n%s", audio::music_bench_table(music).c_str());
        j.begin_object("music");
        audio::write_music_bench_json(j, music);
        j.end_object();
    }
    j.end_object();
    if (!write_text(json_path, j.str() + "\n", &error)) return fail(error);

    const std::string title = "tribbles --bench: " + std::to_string(render.width) + "x" +
                              std::to_string(render.height) + ", " + render.renderer;
    if (!write_png(png_path, render_bench_plot(render, title), &error)) return fail(error);
    std::printf("\nwrote %s and %s\n", json_path.c_str(), png_path.c_str());
    return 0;
}

} // namespace tribbles
