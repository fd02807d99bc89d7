// The bookkeeping of a ring of GPU queries, without GL so it is unit-tested:
// frame N measures into slot N mod size while older slots wait for the GPU;
// results are read oldest first once they are available. When every slot is
// still pending the frame goes unmeasured (skipped) instead of waiting, so
// reading counters never stalls the pipeline. Two slots is double-buffering.
#pragma once
#include <cstdint>
#include <vector>

namespace tribbles::gl {

class QueryRing {
public:
    explicit QueryRing(int slots) : pending_(std::size_t(slots > 0 ? slots : 1), false) {}

    int size() const { return int(pending_.size()); }
    // The slot this frame measures into, or -1 (frame skipped) when the next
    // slot still holds a result the GPU has not delivered.
    int begin() {
        if (pending_[std::size_t(next_)]) {
            ++skipped_;
            current_ = -1;
        } else {
            current_ = next_;
        }
        return current_;
    }
    // The slot begun is now in flight; the next frame takes the next slot.
    void end() {
        if (current_ < 0) return;
        pending_[std::size_t(current_)] = true;
        ++in_flight_;
        next_ = (next_ + 1) % size();
        current_ = -1;
    }
    // Oldest slot in flight (results arrive in submission order), or -1.
    int oldest() const { return in_flight_ ? oldest_ : -1; }
    // The oldest slot's results were read: it may be measured into again.
    void pop() {
        if (!in_flight_) return;
        pending_[std::size_t(oldest_)] = false;
        --in_flight_;
        oldest_ = (oldest_ + 1) % size();
    }
    int in_flight() const { return in_flight_; }
    std::uint64_t skipped() const { return skipped_; } // frames not measured

private:
    std::vector<bool> pending_;
    int next_ = 0, oldest_ = 0, current_ = -1, in_flight_ = 0;
    std::uint64_t skipped_ = 0;
};

} // namespace tribbles::gl
