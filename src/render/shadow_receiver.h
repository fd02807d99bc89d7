// What a receiver program needs to call light_visibility() (shaders/shadow.glsl):
// the `Shadow` uniform block at kShadowBinding and the `u_shadow_map` sampler
// on kShadowTextureUnit. FrameUniforms::attach calls attach_shadow_receiver,
// so every program that reads the frame block is wired for shadows too.
#pragma once
#include "gfx/gl_handles.h"

namespace tribbles {

constexpr GLuint kShadowBinding = 1;
constexpr GLint kShadowTextureUnit = 7; // away from the low units that passes use for their own textures

// Connects the program's Shadow block and shadow sampler, when it has them.
void attach_shadow_receiver(GLuint program);

} // namespace tribbles
