#include "light/light_path.h"

#include <cmath>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace tribbles {
namespace {

constexpr float kPi = 3.14159265358979f;
// Where the light aims: the middle of the floor.
const glm::vec3 kTarget(0.0f);
// Start a little way down the first petal (elevation about 58 degrees) rather
// than overhead, so the first frames already show shadows with a direction.
constexpr double kStartFraction = 0.05;

glm::vec3 polar(float angle_deg, float radius, float height) {
    const float a = glm::radians(angle_deg);
    return {radius * std::cos(a), height, radius * std::sin(a)};
}

// Control points of the three-petal rose. A uniform cubic B-spline passes
// through (P[i-1] + 4 P[i] + P[i+1]) / 6 at knot i, so the petal's zenith
// point is met exactly when the points on either side of it cancel
// horizontally: the last point of one petal is minus the first point of the
// next, rotated by 120 degrees, which holds for a petal that leaves at +30
// degrees and returns at -30.
std::vector<glm::vec3> rose_control_points() {
    const glm::vec3 petal[5] = {{0, 9.0f, 0}, polar(30, 6, 7), polar(55, 12, 1.0f), polar(-55, 12, 1.0f),
                                polar(-30, 6, 7)};
    std::vector<glm::vec3> points;
    for (int k = 0; k < 3; ++k) {
        const float a = glm::radians(120.0f * k), c = std::cos(a), s = std::sin(a);
        for (const glm::vec3& p : petal) points.push_back({c * p.x - s * p.z, p.y, s * p.x + c * p.z});
    }
    return points;
}

// Sunlight through more air near the horizon: dimmer and warmer; the sky
// fill follows, a little bluer and darker at dusk.
void tint_for_elevation(LightSample* s) {
    const float day = glm::smoothstep(0.05f, 0.75f, s->elevation);
    s->color = glm::mix(glm::vec3(1.45f, 0.78f, 0.40f), glm::vec3(1.70f, 1.62f, 1.48f), day);
    s->ambient = glm::mix(glm::vec3(0.11f, 0.11f, 0.17f), glm::vec3(0.16f, 0.18f, 0.24f), day);
}

void angles_from_direction(LightSample* s) {
    s->elevation = std::asin(glm::clamp(s->direction.y, -1.0f, 1.0f));
    const float horizontal = std::sqrt(s->direction.x * s->direction.x + s->direction.z * s->direction.z);
    s->azimuth = horizontal > 1e-7f ? std::atan2(s->direction.x, -s->direction.z) : 0.0f;
    if (s->azimuth < 0) s->azimuth += 2 * kPi;
}

} // namespace

LightPath::LightPath() : path_(rose_control_points(), 8) {}

LightSample LightPath::at(double seconds) const {
    if (desc_.pinned) return from_angles(desc_.pinned_azimuth_deg, desc_.pinned_elevation_deg);
    if (!std::isfinite(seconds)) seconds = 0;
    double loops = seconds * desc_.loops_per_minute / 60.0;
    if (!std::isfinite(loops)) loops = 0;
    // Only the fraction of a loop matters: taken in double before it meets
    // float, so the light is as smooth after hours as in the first minute.
    double fraction = std::fmod(loops + kStartFraction, 1.0);
    if (fraction < 0) fraction += 1.0;
    // Equal time per spline segment (not constant marker speed): the low
    // sweep of a petal is one segment of five, so the light spends about a
    // quarter of the time below 15 degrees instead of two fifths.
    LightSample s;
    s.marker = path_.position(fraction * path_.segments());
    const glm::vec3 to_light = s.marker - kTarget;
    s.direction = glm::normalize(to_light);
    angles_from_direction(&s);
    tint_for_elevation(&s);
    return s;
}

LightSample LightPath::from_angles(float azimuth_deg, float elevation_deg) {
    const float az = glm::radians(std::isfinite(azimuth_deg) ? azimuth_deg : 0.0f);
    const float el = glm::radians(glm::clamp(std::isfinite(elevation_deg) ? elevation_deg : 90.0f, -90.0f, 90.0f));
    LightSample s;
    s.direction = glm::vec3(std::sin(az) * std::cos(el), std::sin(el), -std::cos(az) * std::cos(el));
    s.marker = kTarget + s.direction * kMarkerDistance;
    angles_from_direction(&s);
    tint_for_elevation(&s);
    return s;
}

TunableTable<LightPathDesc> light_tunable_table() {
    using T = LightPathDesc;
    return {
        // member                  name               min max  low  med  ref
        {&T::loops_per_minute,     "light.speed",     0,  60,  {1,  1,  1},
         "loops per minute of the travelling light along its path (0 holds it at the start)"},
        {&T::pinned,               "light.pin",       0,  1,   {0,  0,  0},
         "hold the light at light.azimuth / light.elevation instead of its path (tests, screenshots)"},
        {&T::pinned_azimuth_deg,   "light.azimuth",   0,  360, {35, 35, 35},
         "pinned light's compass direction in degrees: 0 shines from -z, 90 from +x"},
        {&T::pinned_elevation_deg, "light.elevation", 1,  90,  {45, 45, 45},
         "pinned light's height above the horizon in degrees: 90 is straight overhead"},
    };
}

} // namespace tribbles
