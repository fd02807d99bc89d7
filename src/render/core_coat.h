// Whether the fur's solid shadow coat (fur.shadow_solid, render/fur_pass.h)
// hides every core from the light. The shadow pass draws, for each tribble
// the light's frustum holds, one shell up to that height solid; the core lies
// wholly inside that shell, so seen from the light its whole lit side is
// behind the coat and its lookup returns shadow. A core's direct light (the
// shadow taps, diffuse and specular) then adds nothing to the frame, and
// BodyPass can drop it (render.core_coat).
#pragma once
#include "fur/fur_tunables.h"
#include "render/render_tunables.h"

namespace tribbles {

// True when every tribble's shadow shells include a solid coat shell: the
// fewest shadow shells any tribble gets, c, put at least one shell at or
// below fur.shadow_solid (solid * c >= 1; fur.vert draws the shell at
// floor(solid * c) / c), and the fur and the shadows are drawn at all.
bool fur_coat_shadows_cores(const FurTunables& fur, const ShadowTunables& shadow);

} // namespace tribbles
