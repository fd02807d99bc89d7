// Move-only owners of GL object names: a pass holds them as plain members and
// the names are deleted when the pass goes away, in reverse order of creation.
#pragma once
#include <utility>

#include "gfx/gl.h"

namespace tribbles::gl {

template <void (*Delete)(GLuint)>
class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint name) : name_(name) {}
    Handle(Handle&& o) noexcept : name_(std::exchange(o.name_, 0)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            name_ = std::exchange(o.name_, 0);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }

    GLuint get() const { return name_; }
    explicit operator bool() const { return name_ != 0; }
    void reset() {
        if (name_) Delete(name_);
        name_ = 0;
    }

private:
    GLuint name_ = 0;
};

namespace detail {
inline void delete_buffer(GLuint n) { glDeleteBuffers(1, &n); }
inline void delete_vertex_array(GLuint n) { glDeleteVertexArrays(1, &n); }
inline void delete_texture(GLuint n) { glDeleteTextures(1, &n); }
inline void delete_framebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
inline void delete_program(GLuint n) { glDeleteProgram(n); }
inline void delete_query(GLuint n) { glDeleteQueries(1, &n); }
} // namespace detail

using Buffer = Handle<detail::delete_buffer>;
using VertexArray = Handle<detail::delete_vertex_array>;
using Texture = Handle<detail::delete_texture>;
using Framebuffer = Handle<detail::delete_framebuffer>;
using Program = Handle<detail::delete_program>;
using Query = Handle<detail::delete_query>;

// Creation helpers that also label the object for debuggers (KHR_debug).
Buffer make_buffer(GLenum target, const char* label);
VertexArray make_vertex_array(const char* label);
Texture make_texture(GLenum target, const char* label);
// For the bound texture of `target`, whose level 0 is uploaded: its mipmaps,
// trilinear filtering (blend_levels: else the nearest level's bilinear) and
// `wrap` on both axes; then unbinds it.
void finish_mipmapped_texture(GLenum target, GLint wrap, bool blend_levels = true);
Framebuffer make_framebuffer(const char* label);
Query make_query(); // queries can only be labelled once begun
void label_object(GLenum identifier, GLuint name, const char* label);

} // namespace tribbles::gl
