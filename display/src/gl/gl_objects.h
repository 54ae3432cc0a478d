// RAII owners for GL objects, and the compiled program type. Private to display/.
#pragma once

#include <GLES3/gl32.h>

#include <string>
#include <string_view>
#include <utility>

#include "svs/core/result.h"
#include "svs/display/shader_source.h"

namespace svs::display::gl {

// Move-only handle; Deleter is a function deleting one name.
template <void (*Delete)(GLuint)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint name) : name_(name) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  GLuint get() const { return name_; }
  void reset() {
    if (name_ != 0) Delete(name_);
    name_ = 0;
  }

 private:
  GLuint name_ = 0;
};

inline void delete_buffer(GLuint n) { glDeleteBuffers(1, &n); }
inline void delete_vertex_array(GLuint n) { glDeleteVertexArrays(1, &n); }
inline void delete_texture(GLuint n) { glDeleteTextures(1, &n); }
inline void delete_framebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
inline void delete_renderbuffer(GLuint n) { glDeleteRenderbuffers(1, &n); }
inline void delete_program(GLuint n) { glDeleteProgram(n); }

using Buffer = Handle<delete_buffer>;
using VertexArray = Handle<delete_vertex_array>;
using Texture = Handle<delete_texture>;
using Framebuffer = Handle<delete_framebuffer>;
using Renderbuffer = Handle<delete_renderbuffer>;
using Program = Handle<delete_program>;

Buffer make_buffer();
VertexArray make_vertex_array();
Framebuffer make_framebuffer();
Renderbuffer make_renderbuffer();
// An immutable 2D texture with one level, clamped at its edges, filtered by `filter`.
Texture make_texture_2d(GLenum internal_format, int width, int height, GLenum filter);

// Depth (docs/rendering.md "Depth"): reversed Z into a float buffer, the
// near plane at depth 1 and the far one at 0, so depth precision is relative
// to the distance everywhere (a 0.3 m near plane keeps the ground under the
// nose at 0 ft without distant ridges fighting). Camera::projection() maps so.
inline constexpr GLenum kDepthNearer = GL_GREATER;        // a fragment nearer than what is drawn passes
inline constexpr GLenum kDepthNearerOrEqual = GL_GEQUAL;
inline constexpr GLfloat kDepthFar = 0.0f;                // what depth buffers are cleared to
// A 32-bit float depth renderbuffer attached to the bound framebuffer.
Renderbuffer make_depth_renderbuffer(int width, int height);
// Once per context: depth in [0, 1] straight from clip z (GL_EXT_clip_control,
// which Mesa, NVIDIA, AMD, Intel and recent Mali drivers have), and the clear
// depth at the far plane. Without the extension the projection still works, at
// a fixed-point-like precision: false is returned and the caller says so.
bool set_depth_convention();

// Whether the current context lists this GL extension.
bool has_extension(std::string_view name);

// Error naming `what` and the size unless the bound framebuffer is complete.
Status framebuffer_complete(const char* what, int width, int height);

// Compiles and links shaders/<vertex> + shaders/<fragment>. A failure names
// the file and line: "shaders/terrain.frag:12(3): error: ...".
Result<Program> build_program(const std::string& vertex, const std::string& fragment,
                              const ShaderLookup& lookup = embedded_shader_lookup());

GLint uniform(const Program& program, const char* name);

// Error naming `what` if glGetError reports anything.
Status check(const char* what);

}  // namespace svs::display::gl
