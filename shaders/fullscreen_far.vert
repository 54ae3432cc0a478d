#version 320 es
// Full-screen triangle on the far plane (reversed Z: depth 0): with the depth
// test (GL_GEQUAL against a buffer cleared to 0) it shades only the pixels no
// terrain covered: the sky and the sea. v_far_ray: the view ray through the
// pixel, unnormalised; the inverse view-projection has no translation, so the
// unprojected points share one w and the ray is affine across the screen.
precision highp float;
uniform mat4 u_inverse_view_projection;
out vec3 v_far_ray;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  vec4 far_point = u_inverse_view_projection * vec4(p * 2.0 - 1.0, 1.0, 1.0);
  v_far_ray = far_point.xyz / far_point.w;
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
