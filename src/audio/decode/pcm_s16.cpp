#include "audio/decode/pcm_s16.h"

#include <algorithm>
#include <cmath>

namespace tribbles::audio {
namespace {

constexpr float kBoth = 0.70710678f; // -3 dB into each side

// Each channel's weights into the left and right side, in Vorbis I's
// channel order for 1..8 channels.
struct Side {
    float left, right;
};
constexpr Side kL{1, 0}, kR{0, 1}, kC{kBoth, kBoth};
constexpr Side kLayouts[8][8] = {
    {kC},                                 // mono
    {kL, kR},                             // L R
    {kL, kC, kR},                         // L C R
    {kL, kR, kL, kR},                     // FL FR RL RR
    {kL, kC, kR, kL, kR},                 // FL C FR RL RR
    {kL, kC, kR, kL, kR, kC},             // 5.1: ... LFE
    {kL, kC, kR, kL, kR, kC, kC},         // 6.1: FL C FR SL SR RC LFE
    {kL, kC, kR, kL, kR, kL, kR, kC},     // 7.1: FL C FR SL SR RL RR LFE
};

std::int16_t to_s16(float x) {
    return std::int16_t(std::clamp(std::lrint(x * 32768.0f), -32768L, 32767L));
}

} // namespace

void mix_to_s16(const float* const* in, int in_channels, int first, int frames, std::int16_t* out, int out_channels) {
    const int n = std::clamp(in_channels, 1, 8);
    if (out_channels == n) { // as it is
        for (int i = 0; i < frames; ++i)
            for (int c = 0; c < n; ++c) out[i * n + c] = to_s16(in[c][first + i]);
        return;
    }
    const Side* layout = kLayouts[n - 1];
    float sum_left = 0, sum_right = 0;
    for (int c = 0; c < n; ++c) sum_left += layout[c].left, sum_right += layout[c].right;
    for (int i = 0; i < frames; ++i) {
        float left = 0, right = 0, mean = 0;
        for (int c = 0; c < n; ++c) {
            const float x = in[c][first + i];
            left += layout[c].left * x;
            right += layout[c].right * x;
            mean += x;
        }
        if (out_channels == 1) {
            out[i] = to_s16(mean / float(n));
        } else {
            out[2 * i] = to_s16(left / sum_left);
            out[2 * i + 1] = to_s16(right / sum_right);
        }
    }
}

} // namespace tribbles::audio
