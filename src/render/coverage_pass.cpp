#include "render/coverage_pass.h"

#include <algorithm>

#include "gfx/gl.h"

namespace tribbles {

void CoverageMarks::clear(const gl::PassState& target) const {
    if (!enabled_) return;
    gl::apply(marking(target, false));
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
}

gl::PassState CoverageMarks::marking(const gl::PassState& target, bool tribble) const {
    gl::PassState s = target;
    if (enabled_) s.stencil_mark = tribble ? 1 : 0;
    return s;
}

void CoverageMarks::read(int width, int height, std::vector<std::uint8_t>* out) {
    out->assign(std::size_t(width) * std::size_t(height), 0);
    GLint alignment = 4;
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out->data());
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    // GL's rows run bottom-up.
    for (int y = 0; y < height / 2; ++y)
        std::swap_ranges(out->begin() + std::ptrdiff_t(y) * width, out->begin() + std::ptrdiff_t(y + 1) * width,
                         out->begin() + std::ptrdiff_t(height - 1 - y) * width);
}

} // namespace tribbles
