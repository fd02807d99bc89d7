// The travelling directional light. Its marker (the small sun the viewer
// sees) rides a closed uniform cubic B-spline on the demo clock, one spline
// segment per equal slice of time, so it moves C2-smoothly; the light shines
// from the marker toward the middle of the floor. The path is a three-petal
// rose: each petal leaves the zenith, sweeps low across a third of the
// horizon (down to grazing, about 10 degrees) and comes back, so a loop
// passes exactly overhead three times and covers every elevation from
// grazing to straight down. Colour warms toward the horizon.
#pragma once
#include <glm/vec3.hpp>

#include "core/closed_bspline.h"
#include "core/tunable.h"

namespace tribbles {

struct LightSample {
    glm::vec3 direction{0, 1, 0}; // unit vector from surfaces toward the light
    glm::vec3 marker{0, 8, 0};    // world position of the visible marker
    glm::vec3 color{1};           // direct radiance (linear RGB)
    glm::vec3 ambient{0.1f};      // sky fill (linear RGB)
    float elevation = 1.5708f;    // radians above the horizon
    float azimuth = 0;            // radians, compass: 0 from -z, pi/2 from +x
};

// The light's knobs (light.*); defaults are every preset's.
struct LightPathDesc {
    double loops_per_minute = 1.0;   // light.speed; 0 holds the light at its start
    bool pinned = false;             // light.pin: fixed direction instead of the path
    float pinned_azimuth_deg = 35;   // light.azimuth
    float pinned_elevation_deg = 45; // light.elevation
};

TunableTable<LightPathDesc> light_tunable_table();

class LightPath {
public:
    LightPath();
    void configure(const LightPathDesc& desc) { desc_ = desc; }
    const LightPathDesc& desc() const { return desc_; }

    // The light at demo time `seconds` (any finite value; time wraps per loop
    // in double precision, so hours of clock give the same smooth path).
    LightSample at(double seconds) const;
    const ClosedBSpline& path() const { return path_; }

    // The light from a compass azimuth and elevation (degrees); the marker
    // sits kMarkerDistance from the middle of the floor in that direction.
    static LightSample from_angles(float azimuth_deg, float elevation_deg);
    static constexpr float kMarkerDistance = 9.0f;

private:
    ClosedBSpline path_;
    LightPathDesc desc_;
};

} // namespace tribbles
