#include "gfx/gl_handles.h"

#include <cstring>

namespace tribbles::gl {

void label_object(GLenum identifier, GLuint name, const char* label) {
    if (GLEW_KHR_debug && label) glObjectLabel(identifier, name, GLsizei(std::strlen(label)), label);
}

Buffer make_buffer(GLenum target, const char* label) {
    GLuint n = 0;
    glGenBuffers(1, &n);
    glBindBuffer(target, n); // a name becomes an object at its first bind
    label_object(GL_BUFFER, n, label);
    return Buffer(n);
}

VertexArray make_vertex_array(const char* label) {
    GLuint n = 0;
    glGenVertexArrays(1, &n);
    glBindVertexArray(n);
    label_object(GL_VERTEX_ARRAY, n, label);
    return VertexArray(n);
}

Texture make_texture(GLenum target, const char* label) {
    GLuint n = 0;
    glGenTextures(1, &n);
    glBindTexture(target, n);
    label_object(GL_TEXTURE, n, label);
    return Texture(n);
}

void finish_mipmapped_texture(GLenum target, GLint wrap, bool blend_levels) {
    glGenerateMipmap(target);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, blend_levels ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, wrap);
    glBindTexture(target, 0);
}

Framebuffer make_framebuffer(const char* label) {
    GLuint n = 0;
    glGenFramebuffers(1, &n);
    glBindFramebuffer(GL_FRAMEBUFFER, n);
    label_object(GL_FRAMEBUFFER, n, label);
    glBindFramebuffer(GL_FRAMEBUFFER, gl::screen_framebuffer());
    return Framebuffer(n);
}

Query make_query() {
    GLuint n = 0;
    glGenQueries(1, &n);
    return Query(n);
}

} // namespace tribbles::gl
