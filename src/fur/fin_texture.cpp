#include "fur/fin_texture.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "fur/fin_mesh.h"

namespace tribbles {
namespace {

std::uint8_t to_unorm8(float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// One grid line's strip: column x along the line, the band of texels across
// it from `first` to `last` (exclusive) on `face`; transposed for lines
// along t.
void bake_strip(const HairLayout& layout, int face, bool along_t, int first, int last, int height, float tip_alpha,
                std::uint8_t* out) {
    const int size = layout.size;
    const float centre = 0.5f * float(first + last);
    for (int x = 0; x < size; ++x) {
        // Per height row: the light left after crossing the band; and the
        // hair nearest the line, whose colour the fin takes.
        std::vector<float> light(std::size_t(height), 1.0f);
        float nearest = 1e9f;
        const std::uint16_t* front = nullptr;
        for (int y = first; y < last; ++y) {
            const int tx = along_t ? y : x, ty = along_t ? x : y;
            const std::uint16_t* t = &layout.texels[((std::size_t(face) * size + ty) * size + tx) * 4];
            const float s = t[0] / 65535.0f;
            if (s <= 0.0f) continue;
            const float distance = std::fabs(float(y) + 0.5f - centre);
            if (distance < nearest) nearest = distance, front = t;
            for (int r = 0; r < height; ++r) {
                const float h = (float(r) + 0.5f) / float(height);
                if (h < s) light[std::size_t(r)] *= 1.0f - (1.0f + (tip_alpha - 1.0f) * h);
            }
        }
        for (int r = 0; r < height; ++r) {
            std::uint8_t* o = out + (std::size_t(r) * size + x) * 4;
            o[0] = to_unorm8(1.0f - light[std::size_t(r)]);
            o[1] = to_unorm8(front ? front[2] / 65535.0f : 0.5f);
            o[2] = to_unorm8(front ? front[3] / 65535.0f : 0.0f);
            o[3] = 255;
        }
    }
}

} // namespace

FinTexture make_fin_texture(const HairLayout& layout, int subdivisions, int height, float tip_alpha) {
    FinTexture out;
    out.width = layout.size;
    out.height = height;
    out.layers = fin_strip_count(subdivisions);
    out.texels.assign(std::size_t(out.layers) * height * out.width * 4, 0);
    const float cell = float(layout.size) / float(subdivisions);
    for (int face = 0; face < 6; ++face) {
        for (int direction = 0; direction < 2; ++direction) {
            for (int line = 0; line <= subdivisions; ++line) {
                // Half a cell either side of the line, clipped to this face.
                const int first = std::max(0, int(std::lround((float(line) - 0.5f) * cell)));
                const int last = std::min(layout.size, int(std::lround((float(line) + 0.5f) * cell)));
                const int layer = fin_strip(face, direction, line, subdivisions);
                bake_strip(layout, face, direction == 1, first, last, height, tip_alpha,
                           &out.texels[std::size_t(layer) * height * out.width * 4]);
            }
        }
    }
    return out;
}

} // namespace tribbles
