#include "bench/fill_rate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "core/summary_stats.h"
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
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0); // else glTexImage2D reads from that buffer
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl::Texture t = gl::make_texture(GL_TEXTURE_2D, "fill-rate probe");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kTextureSize, kTextureSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

// What a fragment's cost or fate depends on beyond gl::PassState, set to
// GL's defaults (nothing in the frames changes most of these today; the
// probe must not depend on that).
void reset_fragment_state() {
    glDepthRange(0.0, 1.0);
    glBlendEquation(GL_FUNC_ADD);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    for (GLenum cap : {GL_FRAMEBUFFER_SRGB, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_COVERAGE, GL_SAMPLE_MASK,
                       GL_RASTERIZER_DISCARD, GL_COLOR_LOGIC_OP, GL_DEPTH_CLAMP})
        glDisable(cap);
    glActiveTexture(GL_TEXTURE0);
    glBindSampler(0, 0); // unit 0's texture's own filtering
}

// Colour, depth and stencil cleared with their write masks on: the fur's
// state writes no depth, and glClear obeys the depth mask, so clearing
// under it leaves whatever depth the frames (or a new buffer's zeros) left.
void clear_target(const gl::PassState& fill) {
    gl::apply(gl::target_state(fill.framebuffer, fill.viewport[2], fill.viewport[3]));
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

// GL_SAMPLES_PASSED of one quad over its pixels: 1 when every fragment
// passed the depth test, as the rounds' must.
double passed_fraction(double pixels) {
    const gl::Query q = gl::make_query();
    glBeginQuery(GL_SAMPLES_PASSED, q.get());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint64 passed = 0;
    glGetQueryObjectui64v(q.get(), GL_QUERY_RESULT, &passed);
    return double(passed) / pixels;
}

double process_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// One round timed as draw + glFinish, in wall and in the process's CPU
// time; returns its fragments counted by the query the rows use (0
// without it).
double timed_round(int quads, std::vector<double>* round_ms, std::vector<double>* round_cpu_ms) {
    const bool counted = GLEW_ARB_pipeline_statistics_query;
    const gl::Query q = counted ? gl::make_query() : gl::Query{};
    const double cpu0 = process_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    if (counted) glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, q.get());
    for (int i = 0; i < quads; ++i) glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    if (counted) glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    glFinish();
    round_ms->push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    round_cpu_ms->push_back(process_cpu_ms() - cpu0);
    GLuint64 fragments = 0;
    if (counted) glGetQueryObjectui64v(q.get(), GL_QUERY_RESULT, &fragments);
    return double(fragments);
}

} // namespace

gl::PassState fill_state(GLuint fbo, int width, int height) {
    gl::PassState s = gl::target_state(fbo, width, height);
    s.depth_test = gl::DepthTest::LessEqual; // the fur's state
    s.depth_write = false;
    s.blend = gl::Blend::Over;
    s.cull = gl::Cull::Off;
    return s;
}

bool measure_fill_rate(const std::string& shader_dir, int width, int height, int rounds, FillRate* out,
                       std::string* error) {
    const gl::Program program = gl::build_program({shader_dir, "bench_fill", {}}, error);
    if (!program) return false;
    reset_fragment_state(); // first: rasterizer discard would drop the clear too
    const gl::Texture texture = make_probe_texture();
    const gl::VertexArray vao = gl::make_vertex_array("fill-rate probe");
    const double pixels = double(width) * double(height);
    out->quads = int(std::clamp(std::ceil(kFragmentsPerRound / pixels), 4.0, 100000.0));

    const gl::PassState s = fill_state(gl::screen_framebuffer(), width, height);
    clear_target(s);
    gl::apply(s);
    glUseProgram(program.get());
    glUniform1i(gl::uniform(program, "u_texture"), 0);
    glBindTexture(GL_TEXTURE_2D, texture.get());
    glBindVertexArray(vao.get());
    // The check quad is the warm-up too (the shader compiles on first use);
    // the worst of the calls is kept.
    const double passed = passed_fraction(pixels);
    out->passed_fraction = out->round_ms.empty() ? passed : std::min(out->passed_fraction, passed);
    glFinish();
    double counted = 0;
    for (int r = 0; r < rounds; ++r) counted = timed_round(out->quads, &out->round_ms, &out->round_cpu_ms);
    out->fragments_per_round = counted > 0 ? counted : out->quads * pixels;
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
