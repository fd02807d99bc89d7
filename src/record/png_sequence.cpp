#include "record/png_sequence.h"

#include <cstdio>

namespace tribbles::record {

bool PngSequence::add_frame(const Image& frame, std::uint64_t number, std::string* error) const {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06llu.png", (unsigned long long)number);
    return write_png(dir_ + name, frame, error);
}

} // namespace tribbles::record
