#version 320 es
// Full-screen triangle on the far plane (reversed Z: depth 0): with the depth
// test (GL_GEQUAL against a buffer cleared to 0) it shades only the pixels no
// terrain covered: the sky and the sea.
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
