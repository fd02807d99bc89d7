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
// texels (the mean of the log, as the march sums logs).
//
// The texels are those the march samples: mipmapped. A tribble a few dozen
// pixels wide (most of the flight's) reads a texel that averages many hairs,
// whose coverage is the share of them reaching a height, and -ln(1 - share)
// is far less than share * -ln(1 - c) of the crisp hairs near the roots
// (optical depth above the root 1.44 against 2.24): the crisp layout's
// table left coats up to 5% darker than the march, a white coat grey. From
// mip level 3 on the table hardly changes (level 6 is within 0.5%); a
// close-up's crisp hairs agree with it too, the march skipping each hair's
// own texels (tests/render/fur_self_shadow_test.cpp).
#pragma once
#include <array>

#include "fur/hair_layout.h"

namespace tribbles {

constexpr int kOpticalDepthSamples = 9; // heights 0, 1/8, .. 1

struct CoatMedium {
    float tip_alpha = 0.4f;        // coverage at the tips relative to the roots (shaders/fur_hair.glsl kTipAlpha)
    float reference_shells = 32;   // the slab one coverage value stands for
    float max_coverage = 0.999f;   // as the shader clamps it
    float light_loss = 0.1f;       // share of the light a hair takes out of the beam
    float min_variance = 0.0004f;  // a single texel's spread of heights (shaders/fur_hair.glsl kMinVariance)
    int mip_level = 3;             // the hair texture's level the coat is averaged at
};

// A filtered texel's hair coverage at height h from its moments (mean and
// mean square of the hair heights under it), as shaders/fur_hair.glsl's
// hair_coverage() computes it at rest.
float filtered_hair_coverage(float mean, float square, float h, const CoatMedium& medium);

std::array<float, kOpticalDepthSamples> coat_optical_depth(const HairLayout& layout, const CoatMedium& medium);

} // namespace tribbles
