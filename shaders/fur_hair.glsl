// The hair under a point of the coat (fur/hair_layout.h): how far it reaches
// and how much of it covers the point at a height. Every fur program reads
// hair through these (shells, fins, the shadow map's casters); the CPU
// mirror is fur/fur_self_shadow.cpp. Needs frame.glsl (u_time_beat).

const float kBristle = 0.3;        // how much hairs stretch and shrink on a full beat
const float kTipAlpha = 0.4;       // opacity at the tips relative to the roots
const float kMinVariance = 0.0004; // spread of a single texel: a 0.02-high soft edge

// sin(2 pi x) within 0.0011: a parabola per half turn, refined (cheaper than
// sin()'s range reduction and polynomial).
float sin_turns(float x) {
    float y = 2.0 * (fract(x + 0.5) - 0.5); // -1..1: half turns
    float p = 4.0 * y * (1.0 - abs(y));
    return p * (0.775 + 0.225 * abs(p));
}

// Per-hair tremble: on a beat each hair stretches in its own phase (a far,
// filtered texel's phases average out: the whole coat stretches together).
// FUR_STILL: the frame has no beat (render/fur_march.h), so no stretch.
float hair_stretch(vec4 hair) {
#ifdef FUR_STILL
    return 1.0;
#else
    return 1.0 + kBristle * u_time_beat.y * sin_turns(hair.a + u_time_beat.x * (19.0 / 6.2831853));
#endif
}

// The share of hairs under this (filtered) texel that reach height h, from the
// mean and spread of the hair heights below it: a logistic stand-in for the
// normal distribution's tail. One texel of a near tribble is one hair with a
// crisp edge; a far, mipmapped texel is a soft haze of many.
float hair_coverage(vec4 hair, float h) {
    // (h - mean) / spread with both stretched by s: (h / s - r) / sqrt(variance);
    // the logistic's 1.702 and exp's log2(e) folded into one factor.
    float z = (h / hair_stretch(hair) - hair.r) * inversesqrt(max(hair.g - hair.r * hair.r, kMinVariance));
    return mix(1.0, kTipAlpha, h) / (1.0 + exp2(2.4554670 * z));
}

// A shell's opacity: the coverage matched to the reference shell count
// (exponent: reference shells / shells), times its fade-in when partial.
// FUR_FULL_COUNT: drawn at the reference count (exponent 1), where the
// matching 1 - (1 - a)^1 is a itself: no log2 and exp2 (render/fur_march.h).
float hair_alpha(vec4 hair, float h, float exponent, float fade) {
    float a = min(hair_coverage(hair, h), 0.999);
#ifndef FUR_FULL_COUNT
    a = 1.0 - exp2(exponent * log2(1.0 - a));
#endif
    return a * fade;
}
