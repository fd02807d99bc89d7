#include "render/room_pass.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "material/sine_relief.h"
#include "render/frame_uniforms.h"

namespace tribbles {

// Texture coordinates per metre: one relief_ tile per metre of floor.
constexpr float kUvPerMetre = 1.0f;
// Texels per relief_ period: 2 mm on the floor, enough for the bevels to stay
// crisp at the closest the camera gets.
constexpr int kReliefSize = 512;
constexpr GLint kReliefUnit = 0;

namespace {

// The relief as bricks: two courses of one brick each, the second shifted by
// half a brick (texels [0, size) of row r + size are row r's, moved by
// size / 2), so wall coordinates run on across courses with nothing
// staggered in the shader. Its mip levels are those of the tile staggered
// likewise down to one texel per half brick.
Image brick_courses(const Image& tile) {
    Image bricks(tile.width, 2 * tile.height);
    for (int y = 0; y < tile.height; ++y)
        for (int x = 0; x < tile.width; ++x) {
            const std::uint8_t* p = tile.pixel(x, y);
            std::copy(p, p + 4, bricks.pixel(x, y));
            std::copy(p, p + 4, bricks.pixel((x + tile.width / 2) % tile.width, y + tile.height));
        }
    return bricks;
}

gl::Texture upload_relief(const Image& image, const char* label) {
    gl::Texture t = gl::make_texture(GL_TEXTURE_2D, label);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.rgba.data());
    gl::finish_mipmapped_texture(GL_TEXTURE_2D, GL_REPEAT);
    return t;
}

// The box's face in append_box's order that is the floor's top (+y).
constexpr int kTopFace = 2;
constexpr int kIndicesPerFace = 6;

} // namespace

bool RoomPass::init(const RoomPassDesc& desc, std::string* error) {
    for (int m = 0; m < kMaterialCount; ++m)
        for (int light = 0; light < kLightCount; ++light) {
            std::vector<std::string> defines = desc.receiver_defines;
            if (m == kFloor) defines.push_back("ROOM_FLOOR 1");
            defines.push_back("ROOM_LIGHT " + std::to_string(light));
            gl::Program& p = programs_[m][light];
            p = gl::build_program({desc.shader_dir, "room", defines}, error);
            if (!p) return false;
            FrameUniforms::attach(p);
            glUseProgram(p.get());
            glUniform1i(gl::uniform(p, "u_relief"), kReliefUnit);
        }
    glUseProgram(0);
    depth_program_ = gl::build_program({desc.shader_dir, "shadow_room", {}}, error);
    if (!depth_program_) return false;
    depth_matrix_ = gl::uniform(depth_program_, "u_caster_view_projection");

    MeshData data;
    const std::vector<Box> boxes = desc.room->boxes();
    for (const Box& b : boxes) {
        append_box(data, b, kUvPerMetre);
        if (&b == &boxes.front()) wall_first_index_ = GLsizei(data.indices.size());
    }
    // The floor's top first; the rest of the slab and the walls are brick.
    std::rotate(data.indices.begin(), data.indices.begin() + kTopFace * kIndicesPerFace,
                data.indices.begin() + (kTopFace + 1) * kIndicesPerFace);
    for (GLsizei first = 0; first < GLsizei(data.indices.size()); first += kIndicesPerFace)
        faces_.push_back({data.vertices[data.indices[std::size_t(first)]].normal, first == 0 ? kFloor : kWalls, first});
    for (auto& per_material : batches_)
        for (Batch& b : per_material) {
            b.counts.reserve(faces_.size());
            b.offsets.reserve(faces_.size());
        }
    mesh_ = gl::upload_mesh(data, "room");

    const Image tile = make_sine_relief_image(SineRelief{}, kReliefSize);
    relief_[kFloor] = upload_relief(tile, "room floor relief (sine normal map)");
    relief_[kWalls] = upload_relief(brick_courses(tile), "room wall relief (two brick courses)");
    return true;
}

void RoomPass::draw(const glm::vec3& light_direction, const gl::PassState& target, RenderCounters* counters) {
    for (auto& per_material : batches_)
        for (Batch& b : per_material) b.counts.clear(), b.offsets.clear();
    for (const Face& f : faces_) {
        // room.vert's facing is 0 exactly where this is not positive: no
        // direct light whatever the shadow map says.
        const Light light = glm::dot(f.normal, light_direction) > 0.0f ? kShadowed : kAway;
        Batch& b = batches_[f.material][light];
        b.counts.push_back(kIndicesPerFace);
        b.offsets.push_back(reinterpret_cast<const void*>(std::size_t(f.first) * sizeof(std::uint32_t)));
    }
    gl::apply(target);
    glActiveTexture(GL_TEXTURE0 + kReliefUnit);
    glBindVertexArray(mesh_.vao.get());
    for (int m = 0; m < kMaterialCount; ++m) {
        glBindTexture(GL_TEXTURE_2D, relief_[m].get());
        for (int light = 0; light < kLightCount; ++light) {
            const Batch& b = batches_[m][light];
            if (b.counts.empty()) continue;
            glUseProgram(programs_[m][light].get());
            glMultiDrawElements(GL_TRIANGLES, b.counts.data(), GL_UNSIGNED_INT, b.offsets.data(),
                                GLsizei(b.counts.size()));
            counters->draw_calls += 1;
        }
    }
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void RoomPass::draw_depth(const gl::PassState& target, const glm::mat4& light_view_projection,
                          RenderCounters* counters) const {
    // The walls' faces toward the light: a wall is a thick solid, so a
    // receiver behind it, right down to the joints with the floor and the
    // next wall, lies a wall's thickness behind the stored depth (no leaks).
    // The floor slab is left out: it has nothing below it to shade, and from
    // above it would fill the whole map.
    gl::apply(target);
    glUseProgram(depth_program_.get());
    glUniformMatrix4fv(depth_matrix_, 1, GL_FALSE, glm::value_ptr(light_view_projection));
    glBindVertexArray(mesh_.vao.get());
    glDrawElements(GL_TRIANGLES, mesh_.index_count - wall_first_index_, GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(std::size_t(wall_first_index_) * sizeof(std::uint32_t)));
    counters->draw_calls += 1;
    glBindVertexArray(0);
}

} // namespace tribbles
