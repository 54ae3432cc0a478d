#version 320 es
// 2D symbology: positions in pixels, origin top-left.
precision highp float;
layout(location = 0) in vec2 a_position_px;
uniform vec2 u_viewport_px;
void main() {
  vec2 ndc = vec2(a_position_px.x / u_viewport_px.x * 2.0 - 1.0,
                  1.0 - a_position_px.y / u_viewport_px.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
}
