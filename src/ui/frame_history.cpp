#include "ui/frame_history.h"

#include <algorithm>

namespace tribbles {

void FrameHistory::add(const FrameSample& s) {
    ring_[next_] = s;
    next_ = (next_ + 1) % kCapacity;
    stored_ = std::min(stored_ + 1, kCapacity);
    in_window_ = std::min(in_window_ + 1, stored_);
    while (in_window_ > 1 && s.end_s - at(0).end_s > kSeconds) --in_window_;
}

const FrameSample& FrameHistory::at(std::size_t i) const { return at_raw(stored_ - in_window_ + i); }

const FrameSample& FrameHistory::at_raw(std::size_t i) const {
    return ring_[(next_ + kCapacity - stored_ + i) % kCapacity];
}

FrameSample FrameHistory::mean() const {
    FrameSample m;
    m.fragments = 0;
    const std::size_t n = size();
    int known = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const FrameSample& s = at(i);
        m.frame_ms += s.frame_ms;
        m.shadow_ms += s.shadow_ms;
        m.opaque_ms += s.opaque_ms;
        m.fur_ms += s.fur_ms;
        m.overlay_ms += s.overlay_ms;
        if (s.fragments >= 0) {
            m.fragments += s.fragments;
            ++known;
        }
    }
    if (n) {
        const float k = 1.0f / float(n);
        m.frame_ms *= k, m.shadow_ms *= k, m.opaque_ms *= k, m.fur_ms *= k, m.overlay_ms *= k;
        m.end_s = at(n - 1).end_s;
    }
    m.fragments = known ? m.fragments / float(known) : -1;
    return m;
}

float FrameHistory::max_frame_ms() const {
    float most = 0;
    for (std::size_t i = 0, n = size(); i < n; ++i) most = std::max(most, at(i).frame_ms);
    return most;
}

} // namespace tribbles
