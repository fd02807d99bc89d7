#include "gfx/instance_attributes.h"

namespace tribbles::gl {

void point_instance_attributes(const InstanceLayout& layout, std::size_t first) {
    for (int i = 0; i < layout.count; ++i) {
        const InstanceAttribute& a = layout.attributes[i];
        glVertexAttribPointer(a.location, a.floats, GL_FLOAT, GL_FALSE, layout.stride,
                              reinterpret_cast<void*>(first * std::size_t(layout.stride) + a.offset));
    }
}

void enable_instance_attributes(const InstanceLayout& layout) {
    for (int i = 0; i < layout.count; ++i) {
        glEnableVertexAttribArray(layout.attributes[i].location);
        glVertexAttribDivisor(layout.attributes[i].location, 1);
    }
    point_instance_attributes(layout, 0);
}

} // namespace tribbles::gl
