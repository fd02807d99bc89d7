#include <gtest/gtest.h>

#include "gfx/shader.h"

using namespace tribbles;

TEST(ShaderLog, MapsMesaMessagesToFiles) {
    const std::string log = "0:12(7): error: `foo' undeclared\n1:3(1): warning: unused\n";
    const std::string mapped = gl::map_shader_log(log, {"shaders/fur.frag", "shaders/lighting.glsl"});
    EXPECT_EQ(mapped, "shaders/fur.frag:12: error: `foo' undeclared\nshaders/lighting.glsl:3: warning: unused\n");
}

TEST(ShaderLog, MapsNvidiaMessagesToFiles) {
    const std::string mapped = gl::map_shader_log("0(42) : error C1008: undefined variable \"x\"\n", {"a.vert"});
    EXPECT_EQ(mapped, "a.vert:42: error C1008: undefined variable \"x\"\n");
}

TEST(ShaderLog, KeepsUnknownLinesWithTheFileName) {
    EXPECT_EQ(gl::map_shader_log("something odd\n", {"a.vert"}), "a.vert: something odd\n");
}

// Found by tests/fuzz/fuzz_shader_log: a source number too long for an
// integer made std::stoul throw out of the error path.
TEST(ShaderLog, AHugeSourceNumberNamesNoFile) {
    EXPECT_EQ(gl::map_shader_log("99999999999999999999999:3(1): error: x\n", {"a.vert"}),
              "shader source 99999999999999999999999:3: error: x\n");
    EXPECT_EQ(gl::map_shader_log("1:3(1): error: x\n", {"a.vert"}), "shader source 1:3: error: x\n");
}
