// Seeded, platform-independent random numbers. std::mt19937 is portable but
// the std distributions are not, so the demo draws its own floats from
// SplitMix64: the same seed gives the same scene on every machine.
#pragma once
#include <cstdint>

namespace tribbles {

class Rng {
public:
    explicit Rng(std::uint64_t seed) : state_(seed) {}

    std::uint64_t next_u64() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1) with 24 random bits (exact in float).
    float uniform() { return float(next_u64() >> 40) * (1.0f / 16777216.0f); }
    float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
    double uniform_double() { return double(next_u64() >> 11) * (1.0 / 9007199254740992.0); }
    // Uniform integer in [0, n), n > 0.
    std::uint32_t below(std::uint32_t n) { return std::uint32_t((next_u64() >> 32) * n >> 32); }

    // An independent stream for a sub-system, so adding draws in one place
    // does not shift every other random number of the scene.
    Rng fork(std::uint64_t stream) const { return Rng(state_ ^ (stream * 0xD1B54A32D192ED03ull)); }

private:
    std::uint64_t state_;
};

} // namespace tribbles
