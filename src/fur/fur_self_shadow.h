// The coat's optical depth for the analytic self-shadow (fur.self_shadow=1):
// how much fur lies above each height, integrated once from the hair layout
// at start-up. The shader (shaders/fur_shading.glsl) divides it by the
// cosine of the light to the surface and takes exp(-depth): the light
// reaching a shell through the coat above it. The marched reference
// (fur.self_shadow >= 2) walks the same medium through the hairs themselves.
//
// The medium matches how shells stack: hair coverage c stands for an
// opacity c per 1/reference_shells of the fur depth crossed straight, of
// which a hair takes light_loss out of the beam (the rest it scatters on,
// mostly forward: fur is bright), so a slab dh has optical depth
// -ln(1 - c) * light_loss * reference_shells * dh; it is averaged over the
// hairs (the mean of the log, as the march sums logs).
#pragma once
#include <array>

#include "fur/hair_layout.h"

namespace tribbles {

constexpr int kOpticalDepthSamples = 9; // heights 0, 1/8, .. 1

struct CoatMedium {
    float tip_alpha = 0.4f;        // coverage at the tips relative to the roots (shaders/fur.frag kTipAlpha)
    float reference_shells = 32;   // the slab one coverage value stands for
    float max_coverage = 0.999f;   // as the shader clamps it
    float light_loss = 0.1f;       // share of the light a hair takes out of the beam
};

std::array<float, kOpticalDepthSamples> coat_optical_depth(const HairLayout& layout, const CoatMedium& medium);

} // namespace tribbles
