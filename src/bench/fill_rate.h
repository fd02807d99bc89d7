// The limit a row is measured against: how many simple fragments per second
// this renderer fills on this machine, measured in the benchmark's own
// process and context. Full-screen quads of a one-fetch shader drawn with
// the fur's state (depth tested less-or-equal, not written, "over"
// blending), timed as draw + glFinish over enough quads to take a fraction
// of a second. A row's fill floor is its fragments at this rate: the time
// it could take if every fragment were this simple.
#pragma once
#include <string>
#include <vector>

namespace tribbles {

struct FillRate {
    double fragments_per_second = 0; // median over the rounds
    double fragments_per_round = 0;  // quads x width x height
    int quads = 0;                   // per round
    std::vector<double> round_ms;    // every round, in order
};

// Measures `rounds` rounds into the current context's screen framebuffer
// (width x height), appending to *out and updating its median.
bool measure_fill_rate(const std::string& shader_dir, int width, int height, int rounds, FillRate* out,
                       std::string* error);

// Milliseconds `fragments` take at `rate` (0 when the rate is unknown).
double fill_floor_ms(double fragments, const FillRate& rate);

} // namespace tribbles
