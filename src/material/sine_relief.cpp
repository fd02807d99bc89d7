#include "material/sine_relief.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tribbles {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kBend = 0.35f; // how far the ripples meander, in ripple periods

// Distance to the nearest grout line along one axis, in [0, 0.5], and the
// bevel's profile over it: a quarter sine from the groove up to the flat top
// (zero slope where it meets the top, a crease at the groove).
float wrap01(float x) { return x - std::floor(x); }

struct Profile {
    float value, slope; // slope per unit of the coordinate
};

Profile bevel_profile(float x, float width) {
    const float f = wrap01(x);
    const float d = std::min(f, 1.0f - f); // distance to the groove
    const float sign = f < 0.5f ? 1.0f : -1.0f;
    if (d >= width) return {1.0f, 0.0f};
    const float a = 0.5f * kPi * d / width;
    return {std::sin(a), sign * std::cos(a) * 0.5f * kPi / width};
}

} // namespace

float SineRelief::height(glm::vec2 uv) const {
    const Profile bu = bevel_profile(uv.x, bevel), bv = bevel_profile(uv.y, bevel);
    const float pu = std::sin(kPi * wrap01(uv.x)), pv = std::sin(kPi * wrap01(uv.y));
    // Two crossing sine ripples, each bent by a slow sine of the other axis.
    const float wu = 2 * kPi * (ripple_waves * uv.x + kBend * std::sin(2 * kPi * uv.y));
    const float wv = 2 * kPi * (ripple_waves * uv.y + kBend * std::sin(2 * kPi * uv.x));
    return depth * bu.value * bv.value + dome * pu * pv * bu.value * bv.value +
           ripple * (0.5f + 0.25f * (std::sin(wu) + std::sin(wv)));
}

glm::vec2 SineRelief::gradient(glm::vec2 uv) const {
    const Profile bu = bevel_profile(uv.x, bevel), bv = bevel_profile(uv.y, bevel);
    const float fu = wrap01(uv.x), fv = wrap01(uv.y);
    const float pu = std::sin(kPi * fu), pv = std::sin(kPi * fv);
    const float dpu = kPi * std::cos(kPi * fu), dpv = kPi * std::cos(kPi * fv);
    const float wu = 2 * kPi * (ripple_waves * uv.x + kBend * std::sin(2 * kPi * uv.y));
    const float wv = 2 * kPi * (ripple_waves * uv.y + kBend * std::sin(2 * kPi * uv.x));
    const float cu = 0.25f * ripple * std::cos(wu) * 2 * kPi, cv = 0.25f * ripple * std::cos(wv) * 2 * kPi;
    const float bend_u = kBend * 2 * kPi * std::cos(2 * kPi * uv.x), bend_v = kBend * 2 * kPi * std::cos(2 * kPi * uv.y);
    const glm::vec2 d_bevel = depth * glm::vec2(bu.slope * bv.value, bu.value * bv.slope);
    const glm::vec2 d_dome = dome * glm::vec2((dpu * bu.value + pu * bu.slope) * pv * bv.value,
                                              pu * bu.value * (dpv * bv.value + pv * bv.slope));
    const glm::vec2 d_ripple(cu * ripple_waves + cv * bend_u, cu * bend_v + cv * ripple_waves);
    return d_bevel + d_dome + d_ripple;
}

glm::vec3 SineRelief::normal(glm::vec2 uv) const {
    const glm::vec2 g = gradient(uv);
    return glm::normalize(glm::vec3(-g.x, -g.y, 1.0f));
}

Image make_sine_relief_image(const SineRelief& relief, int size) {
    Image image(size, size);
    const float scale = 255.0f / relief.max_height();
    const auto encode = [](float x) { return std::uint8_t(std::lround(std::clamp(x * 0.5f + 0.5f, 0.0f, 1.0f) * 255)); };
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const glm::vec2 uv((x + 0.5f) / size, (y + 0.5f) / size);
            const glm::vec3 n = relief.normal(uv);
            std::uint8_t* p = image.pixel(x, y);
            p[0] = encode(n.x);
            p[1] = encode(n.y);
            p[2] = encode(n.z);
            p[3] = std::uint8_t(std::lround(std::clamp(relief.height(uv) * scale, 0.0f, 255.0f)));
        }
    }
    return image;
}

} // namespace tribbles
