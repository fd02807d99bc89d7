// The limit a row is measured against: how many simple fragments per second
// this renderer fills on this machine, measured in the benchmark's own
// process and context. Full-screen quads of a one-fetch shader drawn with
// the fur's state (depth tested less-or-equal, not written, "over"
// blending), timed as draw + glFinish over enough quads to take a fraction
// of a second. A row's fill floor is its fragments at this rate: the time
// it could take if every fragment were this simple.
//
// The probe sets every piece of state its fragments depend on and clears
// its own target (depth to the far plane), so every quad's every fragment
// passes the depth test and is shaded and blended whatever the frames
// before it left behind; it counts its fragments with the same query the
// rows' fragments come from.
#pragma once
#include <string>
#include <vector>

#include "gfx/pass_state.h"

namespace tribbles {

struct FillRate {
    double fragments_per_second = 0; // median over the rounds
    // Fragments a round, as the rows count theirs (the pipeline-statistics
    // query; quads x width x height where there is none).
    double fragments_per_round = 0;
    // Of a check quad's pixels, the fraction that passed the depth test
    // (GL_SAMPLES_PASSED): 1 when the probe measured what it means to.
    double passed_fraction = 0;
    int quads = 0;                   // per round
    std::vector<double> round_ms;    // every round, in order
    // The process's CPU time in each round (every llvmpipe thread's): what
    // the machine's other load does not stretch.
    std::vector<double> round_cpu_ms;
};

// The state the probe's quads draw with into framebuffer `fbo`: the fur's.
gl::PassState fill_state(GLuint fbo, int width, int height);

// Measures `rounds` rounds into the current context's screen framebuffer
// (width x height), appending to *out and updating its median.
bool measure_fill_rate(const std::string& shader_dir, int width, int height, int rounds, FillRate* out,
                       std::string* error);

// Milliseconds `fragments` take at `rate` (0 when the rate is unknown).
double fill_floor_ms(double fragments, const FillRate& rate);

} // namespace tribbles
