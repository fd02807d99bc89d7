// `--record DIR`: every frame as DIR/frame_NNNNNN.png (numbered from 0 in
// the order rendered), for tools that want lossless frames.
#pragma once
#include <cstdint>
#include <string>

#include "core/image.h"

namespace tribbles::record {

class PngSequence {
public:
    void open(const std::string& dir) { dir_ = dir; }
    bool add_frame(const Image& frame, std::uint64_t number, std::string* error) const;

private:
    std::string dir_;
};

} // namespace tribbles::record
