#include "render/core_coat.h"

#include <algorithm>

namespace tribbles {

bool fur_coat_shadows_cores(const FurTunables& fur, const ShadowTunables& shadow) {
    if (!fur.enabled || !shadow.enabled || !(fur.shadow_solid > 0.0f)) return false;
    // FurPass: shells are clamp(LOD, lod_min_shells, shells) (fur.shells
    // without LOD), at least 1, and at most fur.shadow_shells in the map.
    const int most = std::max(fur.shells, 1);
    const int fewest = fur.lod ? std::clamp(fur.lod_min_shells, 1, most) : most;
    const int shadow_fewest = std::min(fewest, std::max(fur.shadow_shells, 1));
    return fur.shadow_solid * float(shadow_fewest) >= 1.0f;
}

} // namespace tribbles
