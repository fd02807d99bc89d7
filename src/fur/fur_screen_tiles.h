// Where on the screen the fur can land, as a few rectangles: the reduced
// fur target (render/fur_target.h) reduces depth and composites only there,
// not over the whole frame. Each tribble's projected bound marks the tiles
// it touches; the marked tiles come back as rectangles that never overlap
// (the composite blends, so no pixel may be drawn twice).
#pragma once
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace tribbles {

// Pixels [x0, x1) x [y0, y1) of a viewport, y up as GL's window coordinates.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    bool operator==(const PixelRect& o) const { return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1; }
};

// The pixels of a width x height viewport a sphere (world centre and radius)
// can cover under view and projection (perspective): the projected corners of
// its view-aligned bounding cube, one pixel wider each side; the whole
// viewport where the cube reaches the eye's plane, empty off screen.
PixelRect sphere_pixel_rect(const glm::mat4& view, const glm::mat4& projection, glm::vec3 centre, float radius,
                            int width, int height);

// Disjoint rectangles built from runs of pixels, row band by row band: a run
// extends the rectangle that ended at the band above with the same run,
// else starts one. Reused frame to frame.
class RunRects {
public:
    void begin(std::vector<PixelRect>* out); // clears *out
    void add(int x0, int x1, int y0, int y1); // a run of the current band, rows [y0, y1)
    void end_band();

private:
    std::vector<PixelRect>* out_ = nullptr;
    std::vector<std::size_t> open_, next_; // rectangles ending at the last band, and at this one
};

// Reused frame to frame: no allocation once its storage has grown.
class ScreenTiles {
public:
    // No tile marked, over a width x height viewport of tile x tile tiles.
    void reset(int width, int height, int tile);
    void mark(const PixelRect& r);
    // The marked tiles (the unmarked ones with marked false) as disjoint
    // rectangles (clipped to the viewport) into *out: each tile row's runs, a
    // run merged with the same run in the row above.
    void rects(std::vector<PixelRect>* out, bool marked = true);
    bool any() const;

private:
    int width_ = 0, height_ = 0, tile_ = 1, columns_ = 0, rows_ = 0;
    std::vector<unsigned char> marked_;
    RunRects runs_;
};

} // namespace tribbles
