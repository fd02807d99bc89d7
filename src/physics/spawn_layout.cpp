#include "physics/spawn_layout.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/rng.h"

namespace tribbles {
namespace {

// Gap between neighbouring cells' spheres at worst, so no contact exists at
// the first step (a contact at distance 0 would count as touching).
constexpr double kGap = 0.02;

} // namespace

SpawnLayout spawn_tribbles(std::uint64_t seed, int count, const Room& room, const TribbleMaterial& material,
                           const std::vector<KeepClear>& keep_clear) {
    SpawnLayout layout;
    if (count <= 0) return layout;
    Rng rng = Rng(seed).fork(0x5ba1);
    const double r_max = material.radius_max;
    const double cell = 2 * r_max + kGap;
    const int nx = std::max(1, int(std::floor(2 * room.half_width / cell)));
    const int nz = std::max(1, int(std::floor(2 * room.half_depth / cell)));
    // The grid is centred in the room; spare width goes to the walls.
    const double x0 = -nx * cell * 0.5, z0 = -nz * cell * 0.5;

    // Cells that stay clear of every keep-clear sphere (checked against the
    // cell's box, which holds whatever sphere lands in it).
    auto cell_is_free = [&](int ix, int layer, int iz) {
        const glm::dvec3 lo(x0 + ix * cell, layer * cell, z0 + iz * cell), hi = lo + glm::dvec3(cell);
        for (const KeepClear& k : keep_clear)
            if (glm::length(glm::clamp(k.center, lo, hi) - k.center) <= k.radius + kGap) return false;
        return true;
    };

    layout.tribbles.reserve(std::size_t(count));
    std::vector<int> order;
    order.reserve(std::size_t(nx) * std::size_t(nz));
    for (int layer = 0; int(layout.tribbles.size()) < count; ++layer) {
        order.clear();
        for (int i = 0; i < nx * nz; ++i)
            if (cell_is_free(i % nx, layer, i / nx)) order.push_back(i);
        // Fisher-Yates with the scene's RNG: a partial layer is a random
        // scatter, not a row filled from one corner.
        for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(std::uint32_t(i))]);
        for (int c : order) {
            if (int(layout.tribbles.size()) == count) break;
            SpawnedTribble t;
            t.radius = rng.uniform(material.radius_min, material.radius_max);
            const double slack = std::max(0.0, cell * 0.5 - t.radius - kGap * 0.5);
            const double cx = x0 + (c % nx + 0.5) * cell, cz = z0 + (c / nx + 0.5) * cell;
            // The first layer rests a hair above the floor; higher layers drop.
            const double lift = layer == 0 ? 0.001 : rng.uniform(0.0f, float(slack));
            t.position = {cx + rng.uniform(-1.0f, 1.0f) * slack, layer * cell + kGap * 0.5 + t.radius + lift,
                          cz + rng.uniform(-1.0f, 1.0f) * slack};
            // Warm fur colours: browns, oranges, creams.
            t.color = glm::mix(glm::vec3(0.35f, 0.17f, 0.07f), glm::vec3(0.85f, 0.62f, 0.38f), rng.uniform());
            layout.top = std::max(layout.top, t.position.y + t.radius);
            layout.tribbles.push_back(t);
        }
        if (order.empty() && layer > 1000) break; // a keep-out filling every cell: give up, never loop forever
    }
    return layout;
}

} // namespace tribbles
