// Which pixels of a frame show a tribble (its core or its fur), from the
// renderer itself: while the main pass draws, every fragment that lands
// writes the stencil buffer, 1 for cores and fur shells and 0 for the room,
// sky and light marker, so a pixel's last visible writer decides. Fur
// fragments that the shader discards (alpha under 1/255) and anything hidden
// by depth write nothing. The benchmark reads the marks of the reference
// image to measure error where the eye looks (bench/region_error.h).
// Off unless asked: it costs a stencil clear and test per frame.
#pragma once
#include <cstdint>
#include <vector>

#include "gfx/pass_state.h"

namespace tribbles {

class CoverageMarks {
public:
    void set_enabled(bool on) { enabled_ = on; }
    bool enabled() const { return enabled_; }
    // Clears the marks of `target` (its framebuffer bound) to 0.
    void clear(const gl::PassState& target) const;
    // `target` as a pass draws into it whose fragments are (or are not) a
    // tribble's: with the stencil mark set when marking is on.
    gl::PassState marking(const gl::PassState& target, bool tribble) const;
    // The marks of the frame just drawn, row 0 at the top: 1 a tribble, 0 not.
    static void read(int width, int height, std::vector<std::uint8_t>* out);

private:
    bool enabled_ = false;
};

} // namespace tribbles
