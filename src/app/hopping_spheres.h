// Stand-in for the physics world: seeded spheres hopping in place, stepped at
// the fixed simulation rate and interpolated for rendering, so the clock and
// interpolation path is exercised before Bullet arrives.
#pragma once
#include <cstdint>
#include <vector>

#include "render/frame_view.h"
#include "scene/room.h"

namespace tribbles {

class HoppingSpheres {
public:
    void init(std::uint64_t seed, int count, const Room& room);
    void step(double dt);
    // Positions between the last two steps, alpha in [0,1].
    void interpolate(double alpha, std::vector<BodyInstance>* out) const;

private:
    struct Sphere {
        glm::vec3 base;
        float radius, hop_height, phase, rate;
        glm::vec3 color;
    };
    std::vector<Sphere> spheres_;
    std::vector<glm::vec3> previous_, current_;
    double time_ = 0, step_ = 1.0 / 120.0;
};

} // namespace tribbles
