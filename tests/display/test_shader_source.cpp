#include <gtest/gtest.h>

#include <map>

#include "svs/display/shader_source.h"
#include "svs/shaders/embedded.h"

using namespace svs;
using namespace svs::display;

namespace {
ShaderLookup lookup_in(const std::map<std::string, std::string>& files) {
  return [files](const std::string& name) -> std::optional<std::string_view> {
    auto it = files.find(name);
    if (it == files.end()) return std::nullopt;
    return std::string_view(it->second);
  };
}
}  // namespace

TEST(ShaderSource, EveryShaderFileIsEmbeddedAndAssembles) {
  ASSERT_GE(shaders::all().size(), 10u);
  for (const auto& shader : shaders::all()) {
    const std::string name(shader.name);
    if (name.rfind("common/", 0) == 0) continue;  // snippets, included by the stages
    auto a = assemble_shader(name);
    ASSERT_TRUE(a.ok()) << name << ": " << a.error().message;
    EXPECT_EQ(a->text.rfind("#version 320 es", 0), 0u) << name;
    EXPECT_EQ(a->text.find("#include"), std::string::npos) << name;
  }
}

TEST(ShaderSource, IncludesAreInlinedWithLineDirectives) {
  const std::map<std::string, std::string> files = {
      {"main.frag", "#version 320 es\nfloat a;\n#include \"common/x.glsl\"\nfloat b;\n"},
      {"common/x.glsl", "float x;\nfloat y;\n"}};
  auto a = assemble_shader("main.frag", lookup_in(files));
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->files, (std::vector<std::string>{"main.frag", "common/x.glsl"}));
  EXPECT_EQ(a->text,
            "#version 320 es\n#line 2 0\nfloat a;\n#line 1 1\nfloat x;\nfloat y;\n#line 4 0\nfloat b;\n");
}

TEST(ShaderSource, MissingIncludeNamesFileAndLine) {
  const std::map<std::string, std::string> files = {{"main.frag", "#version 320 es\n\n#include \"nope.glsl\"\n"}};
  auto a = assemble_shader("main.frag", lookup_in(files));
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("shaders/main.frag:3"), std::string::npos) << a.error().message;
  EXPECT_NE(a.error().message.find("nope.glsl"), std::string::npos);
}

TEST(ShaderSource, IncludeCycleIsRejected) {
  const std::map<std::string, std::string> files = {{"a.glsl", "#include \"b.glsl\"\n"},
                                                    {"b.glsl", "#include \"a.glsl\"\n"}};
  auto a = assemble_shader("a.glsl", lookup_in(files));
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("cycle"), std::string::npos);
}

TEST(ShaderSource, DriverLogLocationsMapToFileNames) {
  AssembledShader s;
  s.files = {"terrain.frag", "common/lighting.glsl"};
  EXPECT_EQ(map_shader_log("1:7(12): error: `foo' undeclared\n", s),
            "shaders/common/lighting.glsl:7(12): error: `foo' undeclared\n");
  EXPECT_EQ(map_shader_log("ERROR: 0:3: bad\n", s), "ERROR: shaders/terrain.frag:3: bad\n");
}
