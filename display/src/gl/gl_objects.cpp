#include "gl/gl_objects.h"

#include <EGL/egl.h>

#include <cstdio>
#include <string_view>
#include <vector>

#include "svs/display/shader_source.h"

namespace svs::display::gl {

Buffer make_buffer() { GLuint n = 0; glGenBuffers(1, &n); return Buffer(n); }
VertexArray make_vertex_array() { GLuint n = 0; glGenVertexArrays(1, &n); return VertexArray(n); }
Framebuffer make_framebuffer() { GLuint n = 0; glGenFramebuffers(1, &n); return Framebuffer(n); }
Renderbuffer make_renderbuffer() { GLuint n = 0; glGenRenderbuffers(1, &n); return Renderbuffer(n); }

Renderbuffer make_depth_renderbuffer(int w, int h) {
  Renderbuffer depth = make_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, depth.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.get());
  return depth;
}

bool has_extension(std::string_view name) {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e != nullptr && name == e) return true;
  }
  return false;
}

bool set_depth_convention() {
  glClearDepthf(kDepthFar);
  if (!has_extension("GL_EXT_clip_control")) return false;
  using ClipControl = void (*)(GLenum origin, GLenum depth);
  const auto clip_control = reinterpret_cast<ClipControl>(eglGetProcAddress("glClipControlEXT"));
  if (clip_control == nullptr) return false;
  constexpr GLenum kLowerLeft = 0x8CA1, kZeroToOne = 0x935F;  // GL_LOWER_LEFT_EXT, GL_ZERO_TO_ONE_EXT
  clip_control(kLowerLeft, kZeroToOne);
  return true;
}

Texture make_texture_2d(GLenum internal_format, int w, int h, GLenum filter) {
  GLuint n = 0;
  glGenTextures(1, &n);
  glBindTexture(GL_TEXTURE_2D, n);
  glTexStorage2D(GL_TEXTURE_2D, 1, internal_format, w, h);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return Texture(n);
}

Status framebuffer_complete(const char* what, int w, int h) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status == GL_FRAMEBUFFER_COMPLETE) return {};
  return make_error(ErrorCode::kPlatform, std::string(what) + " framebuffer incomplete (" + std::to_string(w) + "x" +
                                              std::to_string(h) + ", status " + std::to_string(status) + ")");
}

namespace {

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

Result<GLuint> compile(GLenum stage, const std::string& name, const ShaderLookup& lookup) {
  auto assembled = assemble_shader(name, lookup);
  if (!assembled) return assembled.error();
  const GLuint shader = glCreateShader(stage);
  const char* text = assembled->text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = map_shader_log(shader_log(shader), *assembled);
    glDeleteShader(shader);
    while (!log.empty() && (log.back() == '\n' || log.back() == '\0')) log.pop_back();
    return make_error(ErrorCode::kFormat, "shader compile failed: " + log);
  }
  return shader;
}

}  // namespace

Result<Program> build_program(const std::string& vertex, const std::string& fragment,
                              const ShaderLookup& lookup) {
  auto vs = compile(GL_VERTEX_SHADER, vertex, lookup);
  if (!vs) return vs.error();
  auto fs = compile(GL_FRAGMENT_SHADER, fragment, lookup);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.error();
  }
  Program program(glCreateProgram());
  glAttachShader(program.get(), *vs);
  glAttachShader(program.get(), *fs);
  glLinkProgram(program.get());
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program.get(), GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
    glGetProgramInfoLog(program.get(), static_cast<GLsizei>(log.size()), nullptr, log.data());
    return make_error(ErrorCode::kFormat,
                      "shader link failed (shaders/" + vertex + " + shaders/" + fragment + "): " + log.data());
  }
  return program;
}

GLint uniform(const Program& program, const char* name) {
  return glGetUniformLocation(program.get(), name);
}

Status check(const char* what) {
  const GLenum err = glGetError();
  if (err == GL_NO_ERROR) return {};
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", err);
  return make_error(ErrorCode::kPlatform, std::string("GL error in ") + what + ": " + code);
}

}  // namespace svs::display::gl
