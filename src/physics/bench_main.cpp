// tribbles-physics-bench: runs the physics benchmark of this build (float or
// double Bullet), prints the table and writes DIR/physics_bench.json as
// {"physics": {...}} (DIR is created if missing). --quick shortens every run (a smoke test, not numbers).
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "physics/physics_bench.h"

using namespace tribbles;

int main(int argc, char** argv) {
    std::string out_dir = "bench";
    PhysicsBenchOptions options;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
            out_dir = argv[++i];
        } else if (!std::strcmp(argv[i], "--quick")) {
            options.counts = {16, 64};
            options.warmup_s = 0.5;
            options.measure_s = 0.5;
            options.settle_s = 1.0;
            options.jitter_s = 0.25;
            options.error_tribbles = 16;
        } else {
            std::fprintf(stderr, "tribbles-physics-bench: unknown option '%s' (use --out DIR, --quick)\n", argv[i]);
            return 2;
        }
    }
    const PhysicsBenchResult result =
        run_physics_bench(options, [](const char* line) { std::fprintf(stderr, "%s\n", line); });
    std::fputs(format_physics_bench(result).c_str(), stdout);

    JsonWriter j;
    j.begin_object().begin_object("physics");
    write_physics_bench(j, result);
    j.end_object().end_object();
    if (::mkdir(out_dir.c_str(), 0777) != 0 && errno != EEXIST) {
        std::fprintf(stderr, "tribbles-physics-bench: cannot create %s\n", out_dir.c_str());
        return 1;
    }
    const std::string path = out_dir + "/physics_bench.json";
    FILE* f = std::fopen(path.c_str(), "wb");
    const bool written = f && std::fwrite(j.str().data(), 1, j.str().size(), f) == j.str().size();
    if (!f || std::fclose(f) != 0 || !written) {
        std::fprintf(stderr, "tribbles-physics-bench: cannot write %s\n", path.c_str());
        return 1;
    }
    std::fprintf(stderr, "wrote %s\n", path.c_str());
    return 0;
}
