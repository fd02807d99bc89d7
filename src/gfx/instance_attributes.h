// Per-instance vertex attributes described once: a pass's instance record is
// a struct, and beside it a table of (location, float components, offset)
// that matches the shader's `layout(location = N) in` declarations. The
// attributes start at gl::attrib::kFirstInstance (after the mesh's own).
#pragma once
#include <cstddef>

#include "gfx/gl.h"

namespace tribbles::gl {

struct InstanceAttribute {
    GLuint location;
    GLint floats;          // components, all GL_FLOAT
    std::size_t offset;    // bytes into the record
};

struct InstanceLayout {
    const InstanceAttribute* attributes;
    int count;
    GLsizei stride;        // bytes per record
};

// With the mesh's vertex array and the instance buffer bound: enables the
// attributes, one step per instance, reading records from the buffer's start.
void enable_instance_attributes(const InstanceLayout& layout);
// Re-points the (enabled) attributes at record `first` of the bound buffer.
void point_instance_attributes(const InstanceLayout& layout, std::size_t first);

} // namespace tribbles::gl
