#include "render/overlay_pass.h"

#include <cstddef>
#include <cstdint>

#include "gfx/shader.h"

namespace tribbles {

bool OverlayPass::init(const OverlayPassDesc& desc, std::string* error) {
    program_ = gl::build_program({desc.shader_dir, "overlay", {}}, error);
    if (!program_) return false;
    pixel_to_ndc_ = gl::uniform(program_, "u_pixel_to_ndc");
    staging_.reserve(std::size_t(kMaxQuads) * 4);

    vao_ = gl::make_vertex_array("overlay");
    vertices_ = gl::make_buffer(GL_ARRAY_BUFFER, "overlay vertices");
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(OverlayVertex),
                          reinterpret_cast<void*>(offsetof(OverlayVertex, rgba)));
    // Quads as two triangles each: one index list for every frame.
    std::vector<std::uint32_t> quad_indices;
    quad_indices.reserve(std::size_t(kMaxQuads) * 6);
    for (std::uint32_t q = 0; q < std::uint32_t(kMaxQuads); ++q)
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) quad_indices.push_back(q * 4 + i);
    indices_ = gl::make_buffer(GL_ELEMENT_ARRAY_BUFFER, "overlay indices");
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(quad_indices.size() * sizeof(std::uint32_t)),
                 quad_indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return true;
}

void OverlayPass::draw(const FrameView& view, const gl::PassState& target, RenderCounters* counters) {
    const int quads = build_overlay(view.overlay, view.beat, view.width, view.height, kMaxQuads, &staging_);
    if (quads == 0) return;

    gl::PassState s = target;
    s.depth_test = gl::DepthTest::Off;
    s.depth_write = false;
    s.cull = gl::Cull::Off; // stb_easy_font's quads come in either winding
    s.blend = gl::Blend::OverAlpha;
    gl::apply(s);
    glUseProgram(program_.get());
    glUniform2f(pixel_to_ndc_, 2.0f / float(view.width), 2.0f / float(view.height));
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
    // Orphan and refill: fresh storage instead of a wait for last frame's draw.
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(staging_.size() * sizeof(OverlayVertex)), staging_.data(), GL_STREAM_DRAW);
    glBindVertexArray(vao_.get());
    glDrawElements(GL_TRIANGLES, quads * 6, GL_UNSIGNED_INT, nullptr);
    counters->draw_calls += 1;
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

} // namespace tribbles
