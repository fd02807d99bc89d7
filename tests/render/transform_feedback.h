// Shader functions tested on the GL without rasterising: the bound program
// runs over points given as vertex data and its feedback varyings are read
// back.
#pragma once
#include <vector>

#include "gfx/gl.h"

namespace tribbles::test {

struct PointAttribute {
    GLuint location;
    int size, offset; // floats
};

// `count` points of `floats_per_point` floats each in `data`, laid out as `attributes`, through the
// bound program; `captured` floats a point come back.
std::vector<float> capture_points(const std::vector<float>& data, int floats_per_point,
                                  const std::vector<PointAttribute>& attributes, int captured);

} // namespace tribbles::test
