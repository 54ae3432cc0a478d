// Shader compilation against the real driver (headless EGL, Mesa llvmpipe).
#include <gtest/gtest.h>

#include <map>

#include "gl/gl_objects.h"
#include "svs/display/platform.h"
#include "svs/shaders/embedded.h"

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
  // Each X.frag pairs with X.vert when there is one, else with the post passes' fullscreen.vert.
  int programs = 0;
  for (const auto& shader : shaders::all()) {
    const std::string name(shader.name);
    if (name.size() < 5 || name.substr(name.size() - 5) != ".frag") continue;
    const std::string stem = name.substr(0, name.size() - 5);
    const std::string vertex = shaders::find(stem + ".vert") != nullptr ? stem + ".vert" : "fullscreen.vert";
    auto program = gl::build_program(vertex, name);
    EXPECT_TRUE(program.ok()) << name << ": " << (program.ok() ? "" : program.error().message);
    ++programs;
  }
  EXPECT_GE(programs, 10);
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
