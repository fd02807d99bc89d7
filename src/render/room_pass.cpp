#include "render/room_pass.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "material/sine_relief.h"
#include "render/frame_uniforms.h"
#include "render/shadow_pass.h"

namespace tribbles {

// Texture coordinates per metre: one relief tile per metre of floor.
constexpr float kUvPerMetre = 1.0f;
// Texels per relief period: 2 mm on the floor, enough for the bevels to stay
// crisp at the closest the camera gets.
constexpr int kReliefSize = 512;
constexpr GLint kReliefUnit = 0;

namespace {

// The relief as bricks: two courses of one brick each, the second shifted by
// half a brick (texels [0, size) of row r + size are row r's, moved by
// size / 2), so wall coordinates run on across courses with nothing
// staggered in the shader. Where the filter reaches over a course's edge it
// reads the course above as the bricks lie (the single tile wrapped onto
// itself).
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

// Patches at most this long on a side: a tribble's shadow covers a dozen, a
// wall's a strip along it; with 25 tribbles about 40% of the floor is out of
// reach (1 m patches: 30%).
constexpr float kPatchMetres = 0.5f;
// A tribble's shadow casters (core and fur, bent and trembling) stay within
// this many times its physics radius: core 0.70 and fur depth 0.34 of it,
// plus the tips' bend (at most 1.2 fur depths) and tremble (at most 0.5).
constexpr float kCasterRadius = 1.65f;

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

    const std::vector<Box> boxes = desc.room->boxes();
    // Without the reach test a face is one patch: smaller triangles cost
    // llvmpipe the 4x4 blocks their edges cut (+13% of the room's fragments).
    RoomMesh room = make_room_mesh(boxes, kUvPerMetre, desc.shadow_reach ? kPatchMetres : INFINITY);
    wall_first_index_ = GLsizei(room.wall_first_index);
    patches_ = room.patches;
    for (auto& per_material : batches_)
        for (Batch& b : per_material) {
            b.counts.reserve(patches_.size());
            b.offsets.reserve(patches_.size());
        }
    casters_.boxes.assign(boxes.begin() + 1, boxes.end()); // the walls: the floor casts on nothing
    shadow_reach_ = desc.shadow_reach;
    mesh_ = gl::upload_mesh(room.mesh, "room");
    floor_footprints_ = desc.floor_footprints;
    floor_tiles_ = desc.floor_tiles && !desc.floor_footprints;
    floor_top_.uv_per_metre = kUvPerMetre;
    floor_top_.min = glm::vec2(INFINITY);
    floor_top_.max = glm::vec2(-INFINITY);
    for (const RoomMeshPatch& p : patches_)
        if (p.floor_top) {
            floor_top_.vertex = room.mesh.vertices[room.mesh.indices[p.first]];
            floor_top_.height = p.corners[0].y;
            for (const glm::vec3& q : p.corners) {
                floor_top_.min = glm::min(floor_top_.min, glm::vec2(q.x, q.z));
                floor_top_.max = glm::max(floor_top_.max, glm::vec2(q.x, q.z));
            }
        }
    footprint_mesh_ = gl::upload_mesh(footprints_, "room floor footprints");

    const Image tile = make_sine_relief_image(SineRelief{}, kReliefSize);
    relief_[kFloor] = upload_relief(tile, "room floor relief (sine normal map)");
    relief_[kWalls] = upload_relief(brick_courses(tile), "room wall relief (two brick courses)");
    return true;
}

void RoomPass::Batch::add(std::uint32_t first) {
    const auto* offset = reinterpret_cast<const void*>(std::size_t(first) * sizeof(std::uint32_t));
    if (!counts.empty() && static_cast<const std::uint32_t*>(offsets.back()) + counts.back() == offset)
        counts.back() += kIndicesPerPatch;
    else
        counts.push_back(kIndicesPerPatch), offsets.push_back(offset);
}

void RoomPass::sort_patches(const FrameView& view, const ShadowPass& shadow, const ShadowTunables& tunables) {
    for (auto& per_material : batches_)
        for (Batch& b : per_material) b.counts.clear(), b.offsets.clear();
    casters_.light_direction = view.light_direction;
    casters_.reach = shadow_filter_reach(shadow.light_view_projection(), shadow.map_size(), tunables.pcf,
                                         tunables.normal_bias);
    casters_.spheres.clear();
    for (const BodyInstance& b : view.bodies) casters_.spheres.push_back({b.position, b.radius * kCasterRadius});
    if (shadow_reach_) reach_.begin(casters_);
    for (const RoomMeshPatch& p : patches_) {
        // room.vert's facing is 0 exactly where this is not positive: no
        // direct light whatever the shadow map says.
        Light light = kAway;
        if (glm::dot(p.normal, view.light_direction) > 0.0f)
            light = !shadow_reach_ || reach_.may_shade(p.corners, p.box - 1) ? kShadowed : kUnshadowed;
        batches_[p.floor_top ? kFloor : kWalls][light].add(p.first);
    }
}

void RoomPass::draw(const FrameView& view, const ShadowPass& shadow, const ShadowTunables& tunables,
                    const gl::PassState& target, RenderCounters* counters) {
    sort_patches(view, shadow, tunables);
    gl::apply(target);
    glActiveTexture(GL_TEXTURE0 + kReliefUnit);
    glBindVertexArray(mesh_.vao.get());
    for (int m = 0; m < kMaterialCount; ++m) {
        glBindTexture(GL_TEXTURE_2D, relief_[m].get());
        for (int light = 0; light < kLightCount; ++light) {
            const Batch& b = batches_[m][light];
            if (b.counts.empty()) continue;
            if (floor_footprints_ && m == kFloor && light == kShadowed) {
                draw_floor_by_footprints(b, target, counters);
                continue;
            }
            if (floor_tiles_ && m == kFloor && light == kShadowed) {
                draw_floor_by_tiles(b, view, target, counters);
                continue;
            }
            glUseProgram(programs_[m][light].get());
            glMultiDrawElements(GL_TRIANGLES, b.counts.data(), GL_UNSIGNED_INT, b.offsets.data(),
                                GLsizei(b.counts.size()));
            counters->draw_calls += 1;
        }
    }
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void RoomPass::draw_floor_by_footprints(const Batch& floor, const gl::PassState& target,
                                        RenderCounters* counters) {
    floor_footprints(casters_, floor_top_, &footprints_);
    if (!footprints_.indices.empty()) {
        glBindVertexArray(footprint_mesh_.vao.get());
        glBindBuffer(GL_ARRAY_BUFFER, footprint_mesh_.vertices.get());
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(footprints_.vertices.size() * sizeof(Vertex)),
                     footprints_.vertices.data(), GL_STREAM_DRAW);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(footprints_.indices.size() * sizeof(std::uint32_t)),
                     footprints_.indices.data(), GL_STREAM_DRAW); // the vertex array's index buffer
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        gl::PassState mark = target;
        mark.stencil_mark = 1;
        gl::apply(mark);
        glUseProgram(programs_[kFloor][kShadowed].get());
        glDrawElements(GL_TRIANGLES, GLsizei(footprints_.indices.size()), GL_UNSIGNED_INT, nullptr);
        counters->draw_calls += 1;
        glBindVertexArray(mesh_.vao.get());
    }
    gl::PassState rest = target;
    rest.stencil_skip = 1; // tested before the shader: the footprints' pixels cost no shading again
    gl::apply(rest);
    glUseProgram(programs_[kFloor][kUnshadowed].get());
    glMultiDrawElements(GL_TRIANGLES, floor.counts.data(), GL_UNSIGNED_INT, floor.offsets.data(),
                        GLsizei(floor.counts.size()));
    counters->draw_calls += 1;
    gl::apply(target);
}

void RoomPass::draw_floor_by_tiles(const Batch& floor, const FrameView& view, const gl::PassState& target,
                                   RenderCounters* counters) {
    floor_footprints(casters_, floor_top_, &footprints_);
    const int width = target.viewport[2], height = target.viewport[3];
    mark_floor_shadow_tiles(footprints_, view.projection * view.view, width, height, &tiles_);
    glEnable(GL_SCISSOR_TEST); // gl::apply turns it off again
    for (const bool shadowed : {true, false}) {
        tiles_.rects(&rects_, shadowed);
        glUseProgram(programs_[kFloor][shadowed ? kShadowed : kUnshadowed].get());
        for (const PixelRect& r : rects_) {
            glScissor(target.viewport[0] + r.x0, target.viewport[1] + r.y0, r.x1 - r.x0, r.y1 - r.y0);
            glMultiDrawElements(GL_TRIANGLES, floor.counts.data(), GL_UNSIGNED_INT, floor.offsets.data(),
                                GLsizei(floor.counts.size()));
            counters->draw_calls += 1;
        }
    }
    glDisable(GL_SCISSOR_TEST);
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
