#include "fur/fur_lod.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

float fur_shell_count(float depth, float distance, float focal_pixels, const FurLodParams& p) {
    const float most = std::max(1.0f, p.max_shells);
    if (!p.enabled) return most;
    const float least = std::min(std::max(1.0f, p.min_shells), most);
    if (!(distance > 1e-4f) || !std::isfinite(focal_pixels) || !std::isfinite(depth)) return most;
    const float pixels = depth * focal_pixels / distance;
    const float count = pixels * p.shells_per_pixel;
    if (!std::isfinite(count)) return most;
    return std::clamp(count, least, most);
}

float shell_fade(int i, float count) {
    const int n = shell_instances(count);
    if (i != n - 1) return 1.0f;
    const float f = count - float(n - 1);
    return std::clamp(f, 0.0f, 1.0f);
}

float compensated_alpha(float a, float count, float reference) {
    a = std::clamp(a, 0.0f, 1.0f);
    if (!(count > 0) || !(reference > 0)) return a;
    return 1.0f - std::pow(1.0f - a, reference / count);
}

} // namespace tribbles
