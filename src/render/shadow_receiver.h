// What a receiver program needs to call light_visibility() (shaders/shadow.glsl):
// built with shadow_receiver_defines() (the filter compiled in), and the
// `Shadow` uniform block at kShadowBinding and the `u_shadow_map` sampler on
// kShadowTextureUnit connected; FrameUniforms::attach does the connecting,
// so every program that reads the frame block is wired for shadows too.
#pragma once
#include <string>
#include <vector>

#include "gfx/gl_handles.h"

namespace tribbles {

constexpr GLuint kShadowBinding = 1;
constexpr GLint kShadowTextureUnit = 7; // away from the low units that passes use for their own textures

// Connects the program's Shadow block and shadow sampler, when it has them.
void attach_shadow_receiver(GLuint program);

// The defines a receiving program is built with: {"SHADOW_PCF k"}, or
// {"SHADOW_PCF 0"} (no lookup at all) when shadows are off. Renderer::init
// passes them to every receiving pass; shadow.enabled and shadow.pcf take
// effect when the renderer is initialised.
std::vector<std::string> shadow_receiver_defines(bool shadows_enabled, int pcf);

} // namespace tribbles
