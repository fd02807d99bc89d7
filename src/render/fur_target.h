// The fur at a fraction of the frame's resolution (fur.scale). llvmpipe pays
// per fragment and per touched 4x4 block, so at half resolution the coat
// costs about a quarter; the shell and mesh LOD see the larger pixels too.
// Only the rectangles the tribbles' bounds cover (fur/fur_screen_tiles.h)
// are reduced and composited, and nothing at all when none is in view.
//   begin():     reduces the scene's depth to the target's size (the NEAREST
//                surface under each low-resolution pixel, so a core hides the
//                fur behind it there) and clears the colour. The scene's own
//                depth texture is read where it has one and no stencil is
//                marked; else, for the march, the depth read back and
//                reduced on the CPU (fur/fur_depth_reduce.h), or a copy.
//   (the coat draws "over" into it: premultiplied colour and coverage)
//   composite(): blends it onto the frame, colour + (1 - coverage) * frame,
//                upsampled bilinearly but depth-aware: a low-resolution
//                texel counts at a full-resolution pixel only where the
//                surface it was tested against is not behind that pixel's,
//                so a core's edge stays crisp in front of fur behind it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "fur/fur_coverage_tiles.h"
#include "fur/fur_depth_reduce.h"
#include "fur/fur_screen_tiles.h"
#include "gfx/gl_handles.h"
#include "gfx/pass_state.h"
#include "gfx/shader.h"

namespace tribbles {

inline void delete_sampler(GLuint n) { glDeleteSamplers(1, &n); }

class FurTarget {
public:
    bool init(const std::string& shader_dir, std::string* error);
    // Starts drawing at `scale` of `scene`'s viewport over `rects` (disjoint,
    // in the viewport's pixels; empty: all of it): false (nothing done) where
    // the scene's depth can be neither read nor copied (another depth format,
    // e.g. a window's own framebuffer); draw at full resolution then.
    // `shells` is the state to draw the shells with; `depth_test`: they test
    // against the target's depth buffer (else only the march reads
    // reduced_depth()).
    bool begin(const gl::PassState& scene, float scale, const std::vector<PixelRect>& rects, bool depth_test,
               gl::PassState* shells);
    // Before begin(): where the scene's depth is no texture, read it back
    // and reduce it on the CPU under this projection (nullptr: copy it).
    void read_depth_back(const glm::mat4* projection);
    // Blends the coat onto `scene` over begin()'s rectangles (its stencil
    // marks with them); with `coverage_tile` > 0 only over their tiles of
    // that many pixels whose taps reach coverage (fur/fur_coverage_tiles.h).
    void composite(const gl::PassState& scene, int coverage_tile);
    int width() const { return width_; }
    int height() const { return height_; }

    // For the ray-marched coat (render/fur_march.h), which tests its samples
    // against a depth texture instead of the depth buffer:
    // copies `scene`'s depth into scene_depth(); false where it cannot (as
    // begin()).
    bool copy_scene_depth(const gl::PassState& scene);
    GLuint scene_depth() const { return scene_depth_.get(); }
    // After begin(): the reduced target's nearest scene depth (its red is
    // the window depth), and the state to draw into its colour alone.
    GLuint reduced_depth() const { return near_.get(); }
    gl::PassState color_only(const gl::PassState& shells) const;

private:
    // Where the composite reads the full-resolution depth and draws.
    struct Source {
        GLuint depth = 0;       // a depth texture
        GLint origin[2] = {0, 0}; // its texel under the viewport's first pixel
        GLuint draw = 0;        // the framebuffer the composite blends into
        bool packed = false;    // read back: GL_UNSIGNED_INT_24_8 in an R32UI texture
    };
    bool find_source(const gl::PassState& scene, bool depth_test, Source* source);
    bool read_back(const gl::PassState& scene);
    void upload_packed(const std::vector<PixelRect>& where);
    void reduce_read_back();
    bool alias_scene_color(GLuint scene_framebuffer);
    void make_scene_depth(int width, int height);
    void make_storage(int width, int height);
    void upload_rects(const gl::PassState& scene, const std::vector<PixelRect>& rects);
    void reduce(const gl::PassState& scene, bool shells);
    void trim_to_coverage(const gl::PassState& scene, int tile);

    gl::Program reduce_, reduce_depth_, composite_, composite_packed_;
    gl::VertexArray quads_;
    gl::Buffer quad_vertices_;
    gl::Framebuffer scene_depth_fbo_, fbo_, color_fbo_, near_fbo_, near_depth_fbo_, scene_color_fbo_;
    gl::Texture scene_depth_, color_, depth_, near_, packed_depth_;
    int scene_width_ = 0, scene_height_ = 0, width_ = 0, height_ = 0;
    int composite_vertices_ = 0, reduce_vertices_ = 0; // composite's first, then reduce's
    Source source_;
    gl::Handle<delete_sampler> depth_sampler_; // nearest, level 0: reads any depth texture
    bool copy_failed_ = false, read_back_failed_ = false;
    bool read_back_ = false;
    float projection22_ = 0, projection32_ = 0;
    int packed_width_ = 0, packed_height_ = 0;
    std::vector<PixelRect> low_rects_;   // the reduce's, in the target's pixels
    std::vector<std::uint32_t> packed_;  // the depth read back
    std::vector<float> near_texels_;     // the CPU's reduce
    NearestDepthReduce nearest_depth_;
    // Reused frame to frame: begin()'s rectangles, the coverage read back
    // and the parts of them it reaches, the rectangles' vertices.
    std::vector<PixelRect> rects_, parts_;
    std::vector<std::uint8_t> coverage_;
    CoverageTiles coverage_tiles_;
    std::vector<float> vertices_;
};

} // namespace tribbles
