#version 320 es
// Full-screen triangle on the far plane (depth 1): with the depth test
// (GL_LEQUAL against a buffer cleared to 1) it shades only the pixels no
// terrain covered: the forward frame's sky.
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
}
