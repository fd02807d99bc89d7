// The coat as a ray march (fur.march): instead of N blended shells, one octagon
// per tribble covering its projected bound, whose fragment shader
// (shaders/fur_march.frag) crosses the view ray with the same shells, outer
// to inner: the same heights, count-matched opacity, fade, bend and hair
// (fur/fur_lod.h, shaders/fur_hair.glsl), composited front to back and
// blended over the frame once. Samples behind the scene's depth (a copy, as a
// texture) are hidden as the depth test hides shell fragments. All tribbles
// in one instanced draw, back to front, so nearer coats blend over farther.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "gfx/gl_handles.h"
#include "gfx/pass_state.h"
#include "fur/fur_tunables.h"
#include "gfx/shader.h"
#include "render/frame_view.h"
#include "render/instance_records.h"

namespace tribbles {

class FurMarch {
public:
    // `defines`: the shells' lit program's; `fur`: fur.march 2 lights every
    // sample as a shell fragment is lit instead of once per pixel,
    // fur.march_pixel_* what else is done once per pixel,
    // fur.march_screen_lod where the hair's mip level comes from, and
    // fur.march_skips adds the programs for frames without a beat and for
    // tribbles drawn at the reference shell count.
    bool init(const std::string& shader_dir, std::vector<std::string> defines, const FurTunables& fur,
              std::string* error);
    explicit operator bool() const { return bool(programs_[0][0]); }
    // Every program draw() may use, for their uniforms (null: not built).
    std::array<const gl::Program*, 4> programs() const;
    // `tribbles`: one record a tribble in draw order, its bend_height.w the
    // shell count, its alpha.x the opacity exponent (1: the reference
    // count); `beat`: the frame's (0: no tremble, no stretch).
    // `scene_depth`: the depth to test against, in `state`'s pixels.
    // `hair_layout`: the shells' texture.
    void draw(const std::vector<FurInstanceRecord>& tribbles, float beat, const gl::PassState& state,
              GLuint hair_layout, GLuint scene_depth, RenderCounters* counters);

private:
    // [still][full]: with fur.march_skips, [1][*] without the tremble and
    // the hairs' stretch (FUR_STILL: a frame whose beat is 0 has neither)
    // and [*][1] without the opacity's count matching (FUR_FULL_COUNT: a
    // tribble at the reference count, exponent 1, needs none; its own run
    // of the back-to-front order). llvmpipe runs both sides of a branch,
    // so these are compiled out rather than branched over.
    gl::Program programs_[2][2];
    gl::VertexArray vao_;
    gl::Buffer instances_;
};

} // namespace tribbles
