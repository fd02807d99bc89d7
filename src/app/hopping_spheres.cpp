#include "app/hopping_spheres.h"

#include <cmath>

#include "core/rng.h"

namespace tribbles {

void HoppingSpheres::init(std::uint64_t seed, int count, const Room& room) {
    Rng rng = Rng(seed).fork(1);
    spheres_.clear();
    for (int i = 0; i < count; ++i) {
        Sphere s;
        s.radius = rng.uniform(0.25f, 0.45f);
        // On a jittered grid, so spheres never overlap.
        const int side = int(std::ceil(std::sqrt(double(count))));
        const float cell_x = 2 * room.half_width / side, cell_z = 2 * room.half_depth / side;
        s.base = {-room.half_width + cell_x * (i % side + 0.5f) + rng.uniform(-0.2f, 0.2f) * cell_x, s.radius,
                  -room.half_depth + cell_z * (i / side + 0.5f) + rng.uniform(-0.2f, 0.2f) * cell_z};
        s.hop_height = rng.uniform(0.1f, 0.8f);
        s.phase = rng.uniform(0.0f, 6.2832f);
        s.rate = rng.uniform(1.5f, 3.0f);
        // Warm fur colours (linear RGB): dark browns through ginger to cream.
        const float t = rng.uniform();
        s.color = t < 0.5f ? glm::mix(glm::vec3(0.10f, 0.05f, 0.02f), glm::vec3(0.40f, 0.17f, 0.05f), t * 2)
                           : glm::mix(glm::vec3(0.40f, 0.17f, 0.05f), glm::vec3(0.62f, 0.50f, 0.36f), t * 2 - 1);
        spheres_.push_back(s);
    }
    time_ = 0;
    current_.assign(spheres_.size(), glm::vec3(0));
    step(0);
    previous_ = current_;
}

void HoppingSpheres::step(double dt) {
    time_ += dt;
    step_ = dt > 0 ? dt : step_;
    previous_ = current_;
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
        const Sphere& s = spheres_[i];
        const double hop = std::fabs(std::sin(time_ * s.rate + s.phase)); // a bounce without a real impact
        current_[i] = s.base + glm::vec3(0, float(hop) * s.hop_height, 0);
    }
}

void HoppingSpheres::interpolate(double alpha, std::vector<BodyInstance>* out) const {
    out->clear();
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
        const glm::vec3 p = glm::mix(previous_[i], current_[i], float(alpha));
        const glm::vec3 velocity = (current_[i] - previous_[i]) / float(step_);
        out->push_back({p, spheres_[i].radius, glm::quat(1, 0, 0, 0), spheres_[i].color, velocity, std::uint32_t(i)});
    }
}

} // namespace tribbles
