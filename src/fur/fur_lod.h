// Shell level of detail. Shells finer than about a pixel apart on screen add
// nothing, so a tribble gets as many shells as its fur depth covers pixels
// (times a factor), between a floor and the `fur.shells` ceiling. The count
// is a real number: shell i sits at height i / count, so when the count
// changes every shell slides a little instead of one popping in or out, and
// the outermost, partial shell fades in with the fraction.
#pragma once
#include "fur/fur_tunables.h"

namespace tribbles {

struct FurLodParams {
    bool enabled = FurTunables{}.lod;                        // fur.lod
    float max_shells = float(FurTunables{}.shells);          // fur.shells
    float min_shells = float(FurTunables{}.lod_min_shells);  // fur.lod_min_shells: even a speck keeps some depth
    float shells_per_pixel = FurTunables{}.lod_shells_per_pixel; // fur.lod_shells_per_pixel: per pixel of projected fur depth
};

// Shells for fur `depth` metres deep seen from `distance` metres through a
// projection whose focal length is `focal_pixels` (height / (2 tan(fov/2))).
float fur_shell_count(float depth, float distance, float focal_pixels, const FurLodParams& params);

// Heights and alpha weights of the shells for a real-valued count.
inline int shell_instances(float count) { return count <= 0 ? 0 : int(count + 0.999f); }
inline float shell_height(int i, float count) { return float(i + 1) / count; } // i = 0 innermost
float shell_fade(int i, float count); // 1, except the last partial shell

// Alpha of one shell so that `count` shells stack to the opacity of
// `reference` shells of alpha `a` (seen straight on): 1 - (1-a)^(ref/count).
float compensated_alpha(float a, float count, float reference);

} // namespace tribbles
