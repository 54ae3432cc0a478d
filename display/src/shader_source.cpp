#include "svs/display/shader_source.h"

#include <regex>
#include <sstream>

#include "svs/shaders/embedded.h"

namespace svs::display {
namespace {

constexpr int kMaxIncludeDepth = 8;

Status append_file(const std::string& name, int depth, AssembledShader& out,
                   std::vector<std::string>& stack, const ShaderLookup& lookup) {
  const std::optional<std::string_view> source = lookup(name);
  if (!source) {
    return make_error(ErrorCode::kIo, "shader file not embedded: shaders/" + name);
  }
  for (const auto& open : stack) {
    if (open == name) return make_error(ErrorCode::kFormat, "shader include cycle at " + name);
  }
  if (depth > kMaxIncludeDepth) return make_error(ErrorCode::kFormat, "shader includes too deep at " + name);
  stack.push_back(name);
  const int file_id = static_cast<int>(out.files.size());
  out.files.push_back(name);

  std::istringstream lines{std::string(*source)};
  std::string line;
  int line_number = 0;
  static const std::regex include_re(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
  while (std::getline(lines, line)) {
    ++line_number;
    std::smatch m;
    if (std::regex_match(line, m, include_re)) {
      const std::string included = m[1].str();
      out.text += "#line 1 " + std::to_string(out.files.size()) + "\n";
      if (Status s = append_file(included, depth + 1, out, stack, lookup); !s) {
        return make_error(s.error().code, "shaders/" + name + ":" + std::to_string(line_number) +
                                              ": " + s.error().message);
      }
      out.text += "#line " + std::to_string(line_number + 1) + " " + std::to_string(file_id) + "\n";
      continue;
    }
    out.text += line;
    out.text += '\n';
    // #version must stay first; tag the next line with our file id.
    if (line_number == 1 && depth == 0 && line.rfind("#version", 0) == 0) {
      out.text += "#line 2 " + std::to_string(file_id) + "\n";
    }
  }
  stack.pop_back();
  return {};
}

}  // namespace

ShaderLookup embedded_shader_lookup() {
  return [](const std::string& name) -> std::optional<std::string_view> {
    const auto* shader = shaders::find(name);
    if (shader == nullptr) return std::nullopt;
    return shader->source;
  };
}

Result<AssembledShader> assemble_shader(const std::string& name, const ShaderLookup& lookup) {
  AssembledShader out;
  std::vector<std::string> stack;
  if (Status s = append_file(name, 0, out, stack, lookup); !s) return s.error();
  return out;
}

std::string map_shader_log(const std::string& log, const AssembledShader& shader) {
  // Mesa: "0:12(5): error: ..."   ANGLE/others: "ERROR: 0:12: ..."
  static const std::regex location_re(R"((\d+):(\d+)(\(\d+\))?:)");
  std::string result;
  auto begin = log.cbegin();
  std::smatch m;
  while (std::regex_search(begin, log.cend(), m, location_re)) {
    result.append(begin, m[0].first);
    const std::size_t id = std::stoul(m[1].str());
    if (id < shader.files.size()) {
      result += "shaders/" + shader.files[id] + ":" + m[2].str() + m[3].str() + ":";
    } else {
      result += m[0].str();
    }
    begin = m[0].second;
  }
  result.append(begin, log.cend());
  return result;
}

}  // namespace svs::display
