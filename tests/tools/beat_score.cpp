// beat_score DETECTED TRUTH MIN_F: the F-measure (+-70 ms) of detected beat
// times against true ones (both one number a line); exits 1 below MIN_F.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "audio/analysis/beat_eval.h"

static std::vector<double> read_times(const char* path) {
    std::vector<double> v;
    if (std::FILE* f = std::fopen(path, "r")) {
        double t;
        while (std::fscanf(f, "%lf", &t) == 1) v.push_back(t);
        std::fclose(f);
    }
    return v;
}

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: beat_score DETECTED TRUTH MIN_F\n");
        return 2;
    }
    const auto s = tribbles::audio::score_beats(read_times(argv[1]), read_times(argv[2]));
    std::printf("F %.3f (precision %.3f, recall %.3f; %d detected, %d true)\n", s.f, s.precision, s.recall, s.detected, s.truth);
    return s.f >= std::atof(argv[3]) ? 0 : 1;
}
