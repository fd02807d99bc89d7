#include "fur/hair_layout.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "core/rng.h"
#include "scene/mesh_data.h"

namespace tribbles {
namespace {

struct Hair {
    glm::vec3 root; // unit vector
    float length, variation, phase;
};

// Hairs bucketed in a 3D grid of cells as wide as a hair, so each texel only
// looks at the hairs in its own and the neighbouring cells.
class HairGrid {
public:
    explicit HairGrid(float cell) : cell_(cell) {}
    void add(int index, const glm::vec3& p) { cells_[key(cell_of(p))].push_back(index); }
    template <class F>
    void for_each_near(const glm::vec3& p, F&& f) const {
        const glm::ivec3 c = cell_of(p);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const auto it = cells_.find(key(c + glm::ivec3(dx, dy, dz)));
                    if (it != cells_.end())
                        for (int i : it->second) f(i);
                }
    }

private:
    glm::ivec3 cell_of(const glm::vec3& p) const { return glm::ivec3(glm::floor(p / cell_)); }
    static std::uint64_t key(const glm::ivec3& c) {
        return (std::uint64_t(std::uint32_t(c.x) & 0x1fffff) << 42) | (std::uint64_t(std::uint32_t(c.y) & 0x1fffff) << 21) |
               std::uint64_t(std::uint32_t(c.z) & 0x1fffff);
    }
    float cell_;
    std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

std::uint16_t to_unorm16(float v) { return std::uint16_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 65535.0f)); }

} // namespace

HairLayout generate_hair_layout(const HairLayoutDesc& d) {
    Rng rng(d.seed);
    const int count = int(std::lround(4.0 * M_PI * d.hairs_per_steradian));
    std::vector<Hair> hairs;
    hairs.reserve(std::size_t(count));
    HairGrid grid(d.root_radius);
    for (int i = 0; i < count; ++i) {
        // Uniform on the sphere: z uniform in [-1,1], azimuth uniform.
        const float z = rng.uniform(-1.0f, 1.0f), a = rng.uniform(0.0f, 6.2831853f);
        const float r = std::sqrt(std::max(0.0f, 1 - z * z));
        Hair h{{r * std::cos(a), r * std::sin(a), z}, 0, 0, 0};
        // Lengths lean long (most hairs reach the outer shells, a few stay short).
        h.length = d.min_length + (d.max_length - d.min_length) * std::sqrt(rng.uniform());
        h.variation = rng.uniform();
        h.phase = rng.uniform();
        grid.add(i, h.root);
        hairs.push_back(h);
    }

    HairLayout out;
    out.size = d.size;
    out.hair_count = count;
    out.texels.assign(std::size_t(6) * d.size * d.size * 4, 0);
    std::size_t covered = 0;
    for (int face = 0; face < 6; ++face) {
        for (int y = 0; y < d.size; ++y) {
            for (int x = 0; x < d.size; ++x) {
                const glm::vec3 p = glm::normalize(cube_sphere_point(face, (x + 0.5f) / d.size, (y + 0.5f) / d.size));
                // Where hairs overlap the tallest one at this point wins: it is
                // what a shell at any height sees (max of the cone heights).
                int best = -1;
                float best_s = 0;
                grid.for_each_near(p, [&](int i) {
                    const Hair& h = hairs[std::size_t(i)];
                    const float height = h.length * (1.0f - glm::distance(p, h.root) / d.root_radius);
                    if (height > best_s) best_s = height, best = i;
                });
                std::uint16_t* t = &out.texels[((std::size_t(face) * d.size + y) * d.size + x) * 4];
                if (best < 0) {
                    t[2] = to_unorm16(0.5f);
                    continue;
                }
                const Hair& h = hairs[std::size_t(best)];
                t[0] = to_unorm16(best_s);
                t[1] = to_unorm16(best_s * best_s);
                t[2] = to_unorm16(h.variation);
                t[3] = to_unorm16(h.phase);
                ++covered;
            }
        }
    }
    out.coverage = double(covered) / double(6 * d.size * d.size);
    return out;
}

} // namespace tribbles
