#include "fur/hair_layout.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/rng.h"
#include "scene/mesh_data.h"

namespace tribbles {
namespace {

struct Hair {
    glm::vec3 root; // unit vector
    float length, variation, phase;
};

// Hairs bucketed in a 3D grid of cells two hair radii wide, sorted by cell and
// found through an open-addressing table: a point's hairs (those within one
// radius) lie in the 2x2x2 cells nearest to it.
class HairGrid {
public:
    HairGrid(float radius, const std::vector<glm::vec3>& roots) : cell_(2 * radius) {
        order_.resize(roots.size());
        std::vector<std::uint64_t> keys(roots.size());
        for (std::size_t i = 0; i < roots.size(); ++i) keys[i] = key(glm::ivec3(glm::floor(roots[i] / cell_)));
        for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = int(i);
        std::sort(order_.begin(), order_.end(), [&](int a, int b) { return keys[std::size_t(a)] < keys[std::size_t(b)]; });
        std::size_t capacity = 16;
        while (capacity < roots.size() * 2) capacity *= 2;
        slots_.assign(capacity, Slot{});
        for (std::size_t i = 0; i < order_.size();) {
            const std::uint64_t k = keys[std::size_t(order_[i])];
            std::size_t j = i;
            while (j < order_.size() && keys[std::size_t(order_[j])] == k) ++j;
            Slot& s = probe(k);
            s = Slot{k, std::uint32_t(i), std::uint32_t(j - i)};
            i = j;
        }
    }
    template <class F>
    void for_each_near(const glm::vec3& p, F&& f) const {
        // The cell corner nearest to p: the 2x2x2 cells around it hold every
        // hair within one radius (half a cell) of p.
        const glm::ivec3 base(glm::floor(p / cell_ - 0.5f));
        for (int dz = 0; dz <= 1; ++dz)
            for (int dy = 0; dy <= 1; ++dy)
                for (int dx = 0; dx <= 1; ++dx) {
                    const Slot& s = const_cast<HairGrid*>(this)->probe(key(base + glm::ivec3(dx, dy, dz)));
                    for (std::uint32_t i = 0; i < s.count; ++i) f(order_[s.start + i]);
                }
    }

private:
    struct Slot {
        std::uint64_t key = ~0ull;
        std::uint32_t start = 0, count = 0;
    };
    static std::uint64_t key(const glm::ivec3& c) {
        return (std::uint64_t(std::uint32_t(c.x) & 0x1fffff) << 42) | (std::uint64_t(std::uint32_t(c.y) & 0x1fffff) << 21) |
               std::uint64_t(std::uint32_t(c.z) & 0x1fffff);
    }
    // The slot holding `k`, or the empty one where it would go.
    Slot& probe(std::uint64_t k) {
        std::size_t i = std::size_t((k * 0x9E3779B97F4A7C15ull) >> 20) & (slots_.size() - 1);
        while (slots_[i].key != k && slots_[i].key != ~0ull) i = (i + 1) & (slots_.size() - 1);
        return slots_[i];
    }
    float cell_;
    std::vector<int> order_;
    std::vector<Slot> slots_;
};

std::uint16_t to_unorm16(float v) { return std::uint16_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 65535.0f)); }

} // namespace

HairLayout generate_hair_layout(const HairLayoutDesc& d) {
    Rng rng(d.seed);
    const int count = int(std::lround(4.0 * M_PI * d.hairs_per_steradian));
    std::vector<Hair> hairs;
    hairs.reserve(std::size_t(count));
    for (int i = 0; i < count; ++i) {
        // Uniform on the sphere: z uniform in [-1,1], azimuth uniform.
        const float z = rng.uniform(-1.0f, 1.0f), a = rng.uniform(0.0f, 6.2831853f);
        const float r = std::sqrt(std::max(0.0f, 1 - z * z));
        Hair h{{r * std::cos(a), r * std::sin(a), z}, 0, 0, 0};
        // Lengths lean long (most hairs reach the outer shells, a few stay short).
        h.length = d.min_length + (d.max_length - d.min_length) * std::sqrt(rng.uniform());
        h.variation = rng.uniform();
        h.phase = rng.uniform();
        hairs.push_back(h);
    }
    std::vector<glm::vec3> roots;
    roots.reserve(hairs.size());
    for (const Hair& h : hairs) roots.push_back(h.root);
    const HairGrid grid(d.root_radius, roots);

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
