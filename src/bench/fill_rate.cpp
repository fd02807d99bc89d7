#include "bench/fill_rate.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/summary_stats.h"
#include "gfx/pass_state.h"
#include "gfx/shader.h"

namespace tribbles {
namespace {

// Enough fragments per round to time well on a software rasterizer (about
// a fifth of a second at 300 M/s), in whole quads.
constexpr double kFragmentsPerRound = 60e6;
constexpr int kTextureSize = 64;

gl::Texture make_probe_texture() {
    std::vector<unsigned char> texels(kTextureSize * kTextureSize * 4);
    for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<unsigned char>((i * 37) & 0xff);
    gl::Texture t = gl::make_texture(GL_TEXTURE_2D, "fill-rate probe");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kTextureSize, kTextureSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

} // namespace

bool measure_fill_rate(const std::string& shader_dir, int width, int height, int rounds, FillRate* out,
                       std::string* error) {
    const gl::Program program = gl::build_program({shader_dir, "bench_fill", {}}, error);
    if (!program) return false;
    const gl::Texture texture = make_probe_texture();
    const gl::VertexArray vao = gl::make_vertex_array("fill-rate probe");
    const double pixels = double(width) * double(height);
    out->quads = int(std::clamp(std::ceil(kFragmentsPerRound / pixels), 4.0, 100000.0));
    out->fragments_per_round = out->quads * pixels;

    gl::PassState s = gl::target_state(gl::screen_framebuffer(), width, height);
    s.depth_test = gl::DepthTest::LessEqual; // the fur's state
    s.depth_write = false;
    s.blend = gl::Blend::Over;
    s.cull = gl::Cull::Off;
    gl::apply(s);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(program.get());
    glUniform1i(gl::uniform(program, "u_texture"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture.get());
    glBindVertexArray(vao.get());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4); // warm-up: the shader is compiled on first use
    glFinish();
    for (int r = 0; r < rounds; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int q = 0; q < out->quads; ++q) glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glFinish();
        out->round_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    const double ms = summarize(out->round_ms).median;
    out->fragments_per_second = ms > 0 ? out->fragments_per_round / (ms / 1000.0) : 0;
    return true;
}

double fill_floor_ms(double fragments, const FillRate& rate) {
    return rate.fragments_per_second > 0 ? 1000.0 * fragments / rate.fragments_per_second : 0;
}

} // namespace tribbles
