// Shader compilation against the real driver (headless EGL, Mesa llvmpipe).
#include <gtest/gtest.h>

#include <map>

#include "gl/gl_objects.h"
#include "svs/display/platform.h"

using namespace svs;
using namespace svs::display;

TEST(GlShaders, HeadlessPlatformGivesGles32) {
  auto platform = create_headless_platform();
  ASSERT_TRUE(platform.ok()) << platform.error().message;
  EXPECT_FALSE((*platform)->has_window());
  EXPECT_NE((*platform)->gl_description().find("OpenGL ES 3.2"), std::string::npos)
      << (*platform)->gl_description();
}

TEST(GlShaders, EveryEmbeddedProgramCompilesAndLinks) {
  auto platform = create_headless_platform();
  ASSERT_TRUE(platform.ok()) << platform.error().message;
  for (auto [vs, fs] : {std::pair{"terrain.vert", "terrain.frag"}, std::pair{"sky.vert", "sky.frag"},
                        std::pair{"overlay.vert", "overlay.frag"}}) {
    auto program = gl::build_program(vs, fs);
    EXPECT_TRUE(program.ok()) << (program.ok() ? "" : program.error().message);
  }
}

TEST(GlShaders, CompileErrorNamesTheFileAndLine) {
  auto platform = create_headless_platform();
  ASSERT_TRUE(platform.ok()) << platform.error().message;
  const std::map<std::string, std::string> files = {
      {"ok.vert", "#version 320 es\nvoid main() { gl_Position = vec4(0.0); }\n"},
      {"broken.frag",
       "#version 320 es\nprecision mediump float;\n#include \"common/helper.glsl\"\nout vec4 c;\n"
       "void main() { c = helper(); }\n"},
      {"common/helper.glsl", "vec4 helper() {\n  return undefined_thing;\n}\n"}};
  ShaderLookup lookup = [&files](const std::string& name) -> std::optional<std::string_view> {
    auto it = files.find(name);
    if (it == files.end()) return std::nullopt;
    return std::string_view(it->second);
  };
  auto program = gl::build_program("ok.vert", "broken.frag", lookup);
  ASSERT_FALSE(program.ok());
  EXPECT_NE(program.error().message.find("shaders/common/helper.glsl:2"), std::string::npos)
      << program.error().message;
}
