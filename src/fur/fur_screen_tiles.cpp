#include "fur/fur_screen_tiles.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

PixelRect sphere_pixel_rect(const glm::mat4& view, const glm::mat4& projection, glm::vec3 centre, float radius,
                            int width, int height) {
    const PixelRect all{0, 0, width, height};
    const glm::vec3 c = glm::vec3(view * glm::vec4(centre, 1.0f));
    const float near = projection[3][2] / (projection[2][2] - 1.0f); // as fur_march.vert
    if (c.z - radius > -near) return PixelRect{}; // wholly on the eye's side of the near plane
    if (c.z + radius > -near) return all;         // reaches through it
    float lo_x = 1e30f, lo_y = 1e30f, hi_x = -1e30f, hi_y = -1e30f;
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 corner = c + radius * glm::vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
        const glm::vec4 clip = projection * glm::vec4(corner, 1.0f);
        const float x = (clip.x / clip.w * 0.5f + 0.5f) * float(width), y = (clip.y / clip.w * 0.5f + 0.5f) * float(height);
        lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    }
    PixelRect r;
    r.x0 = std::max(0, int(std::floor(lo_x)) - 1);
    r.y0 = std::max(0, int(std::floor(lo_y)) - 1);
    r.x1 = std::min(width, int(std::ceil(hi_x)) + 1);
    r.y1 = std::min(height, int(std::ceil(hi_y)) + 1);
    if (r.empty()) return PixelRect{};
    return r;
}

void ScreenTiles::reset(int width, int height, int tile) {
    width_ = std::max(width, 0);
    height_ = std::max(height, 0);
    tile_ = std::max(tile, 1);
    columns_ = (width_ + tile_ - 1) / tile_;
    rows_ = (height_ + tile_ - 1) / tile_;
    marked_.assign(std::size_t(columns_) * std::size_t(rows_), 0);
}

void ScreenTiles::mark(const PixelRect& r) {
    const int x0 = std::max(r.x0, 0), y0 = std::max(r.y0, 0), x1 = std::min(r.x1, width_), y1 = std::min(r.y1, height_);
    if (x1 <= x0 || y1 <= y0) return;
    for (int ty = y0 / tile_; ty <= (y1 - 1) / tile_; ++ty)
        std::fill_n(marked_.begin() + std::ptrdiff_t(ty * columns_ + x0 / tile_), (x1 - 1) / tile_ - x0 / tile_ + 1, 1);
}

bool ScreenTiles::any() const { return std::find(marked_.begin(), marked_.end(), 1) != marked_.end(); }

void RunRects::begin(std::vector<PixelRect>* out) {
    out_ = out;
    out_->clear();
    open_.clear();
    next_.clear();
}

void RunRects::add(int x0, int x1, int y0, int y1) {
    std::vector<PixelRect>& out = *out_;
    const auto same = std::find_if(open_.begin(), open_.end(), [&](std::size_t i) {
        return out[i].x0 == x0 && out[i].x1 == x1 && out[i].y1 == y0;
    });
    if (same != open_.end()) {
        out[*same].y1 = y1;
        next_.push_back(*same);
    } else {
        next_.push_back(out.size());
        out.push_back({x0, y0, x1, y1});
    }
}

void RunRects::end_band() {
    open_.swap(next_);
    next_.clear();
}

void ScreenTiles::rects(std::vector<PixelRect>* rects, bool marked) {
    const unsigned char wanted = marked ? 1 : 0;
    runs_.begin(rects);
    for (int ty = 0; ty < rows_; ++ty) {
        const int y0 = ty * tile_, y1 = std::min(height_, y0 + tile_);
        for (int tx = 0; tx < columns_;) {
            if (marked_[std::size_t(ty * columns_ + tx)] != wanted) {
                ++tx;
                continue;
            }
            int end = tx;
            while (end < columns_ && marked_[std::size_t(ty * columns_ + end)] == wanted) ++end;
            runs_.add(tx * tile_, std::min(width_, end * tile_), y0, y1);
            tx = end;
        }
        runs_.end_band();
    }
}

} // namespace tribbles
