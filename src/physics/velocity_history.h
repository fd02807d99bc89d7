// The last N velocity samples of one body in a fixed ring, and their mean:
// what the fur bends against (SPEC: "the mean of the last 20 velocity
// vectors"). Sampled once per physics step, not per frame, so the window is
// a fixed 20/hz seconds of simulated time (1/6 s at 120 Hz): the bend is the
// same at 30 and 144 fps, headless and windowed, and replays bit for bit.
#pragma once
#include <array>

#include <glm/vec3.hpp>

namespace tribbles {

template <int N>
class VelocityHistoryN {
public:
    static constexpr int kSize = N;

    void push(const glm::vec3& v) {
        samples_[std::size_t(next_)] = v;
        next_ = next_ + 1 == N ? 0 : next_ + 1;
        if (count_ < N) ++count_;
        // Summed afresh over the ring (N adds): a running sum would drift
        // over hours of additions and subtractions of different magnitudes.
        glm::vec3 sum(0);
        for (int i = 0; i < count_; ++i) sum += samples_[std::size_t(i)];
        mean_ = sum / float(count_);
        zero_run_ = (v.x == 0 && v.y == 0 && v.z == 0) ? zero_run_ + 1 : 0;
    }
    // True once N zero samples in a row have been pushed: the ring holds only
    // zeros and the mean is exactly zero, so a sleeping body can skip push().
    bool all_zero() const { return zero_run_ >= N; }
    const glm::vec3& mean() const { return mean_; }
    int count() const { return count_; }
    void clear() { *this = VelocityHistoryN(); }

private:
    std::array<glm::vec3, N> samples_{};
    glm::vec3 mean_{0};
    int next_ = 0, count_ = 0, zero_run_ = 0;
};

using VelocityHistory = VelocityHistoryN<20>;

} // namespace tribbles
