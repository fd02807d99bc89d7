#include "fur/fur_bend.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/finite.h"
#include "scene/gravity.h"

namespace tribbles {
namespace {

glm::vec3 cap_length(const glm::vec3& v, float max_length) {
    const float len = glm::length(v);
    return len > max_length ? v * (max_length / len) : v;
}

} // namespace

glm::vec3 fur_bend(const glm::vec3& gravity_world, const glm::vec3& velocity_world, const glm::quat& q,
                   const FurBendParams& p) {
    glm::quat orientation = q;
    const float qlen = glm::length(orientation);
    if (!std::isfinite(qlen) || qlen < 1e-6f) orientation = glm::quat(1, 0, 0, 0);
    else orientation /= qlen;
    const glm::quat world_to_model = glm::conjugate(orientation);

    glm::vec3 bend(0.0f);
    if (finite(gravity_world)) {
        // Sag grows with gravity's strength (1 at kGravity), saturating at 2 g.
        const glm::vec3 g = world_to_model * gravity_world;
        bend += cap_length(g * (p.gravity_sag / float(kGravity)), 2.0f * p.gravity_sag);
    }
    if (finite(velocity_world)) {
        const float speed = glm::length(velocity_world);
        if (speed > 1e-6f && std::isfinite(speed)) {
            // tanh saturates: at 1000 m/s the fur lies back, it does not leave.
            const float strength = p.motion_bend * std::tanh(speed / p.reference_speed);
            bend -= (world_to_model * (velocity_world / speed)) * strength;
        }
    }
    bend = cap_length(bend, p.max_bend);
    return finite(bend) ? bend : glm::vec3(0.0f);
}

glm::vec3 tremble_direction(const glm::vec3& n, float time) {
    // Two tangents of the sphere at n, turned by slow waves over the surface so
    // neighbouring hairs move together and distant ones do not. The waves are
    // long (about one and a half around the ball): a shorter wave would make
    // the offset change faster than the shell is wide and fold it.
    const glm::vec3 helper = std::fabs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 t1 = glm::normalize(glm::cross(helper, n)), t2 = glm::cross(n, t1);
    const float phase = 6.2831853f * (n.x * 0.9f + n.y * 1.3f + n.z * 0.7f);
    const float a = std::sin(time * 23.0f + phase), b = std::cos(time * 17.0f + phase * 1.3f);
    return t1 * a + t2 * b;
}

glm::vec3 shell_offset(const glm::vec3& n, float h, const glm::vec3& bend, float beat, float time,
                       const FurBendParams& p) {
    if (!std::isfinite(h)) h = 0;
    h = std::fmin(std::fmax(h, 0.0f), 1.0f);
    if (!std::isfinite(beat)) beat = 0;
    beat = std::fmin(std::fmax(beat, 0.0f), 1.0f);
    if (!std::isfinite(time)) time = 0;
    glm::vec3 b = finite(bend) ? cap_length(bend, p.max_bend) : glm::vec3(0.0f);
    b += tremble_direction(n, time) * (p.tremble * beat);
    // Clamp the inward radial part: shells stay nested, never inside out.
    const float radial = glm::dot(b, n);
    if (radial < -kMaxInwardBend) b += n * (-kMaxInwardBend - radial);
    return b * (h * h);
}

} // namespace tribbles
