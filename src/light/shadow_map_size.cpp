#include "light/shadow_map_size.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

int shadow_map_size(int max_size, float texels_per_pixel, int width, int height) {
    if (!(texels_per_pixel > 0) || max_size <= kMinShadowMapSize) return max_size;
    const double needed = double(texels_per_pixel) * double(std::max({width, height, 1}));
    int size = kMinShadowMapSize;
    while (size < max_size && size < needed) size *= 2;
    return std::min(size, max_size);
}

} // namespace tribbles
