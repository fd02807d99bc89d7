#include "fur/shell_mesh_lod.h"

#include <cmath>

namespace tribbles {

float cube_sphere_sag(int subdivisions) {
    // A quad of the spherified cube spans at most ~1.2 times a quarter turn /
    // n along an edge, so its diagonal at most sqrt(2) times that; the flat
    // triangle's deepest point lies no deeper than that chord's middle.
    const float n = float(subdivisions < 1 ? 1 : subdivisions);
    const float diagonal = 1.2f * std::sqrt(2.0f) * 1.5707963f / n;
    return 1.0f - std::cos(0.5f * std::fmin(diagonal, 3.1415926f));
}

int shell_mesh_level(float radius_px, float max_error_px) {
    if (!(max_error_px > 0) || !std::isfinite(radius_px)) return 0;
    int level = 0;
    for (int i = 1; i < kShellMeshLevelCount; ++i)
        if (cube_sphere_sag(kShellMeshLevels[i]) * radius_px <= max_error_px) level = i;
    return level;
}

} // namespace tribbles
