// How many texels the shadow map needs for a view. The fitted frustum's
// window spans what the camera sees, so texels across the window per pixel
// across the screen is what sets the shadow's sharpness on screen: the map
// gets `texels_per_pixel` texels per pixel of the view's longer side,
// rounded up to a power of two (the size changes only when the view is
// resized), never fewer than kMinShadowMapSize and never more than
// `max_size` (shadow.size). texels_per_pixel <= 0: always max_size.
#pragma once

namespace tribbles {

constexpr int kMinShadowMapSize = 128;

int shadow_map_size(int max_size, float texels_per_pixel, int width, int height);

} // namespace tribbles
