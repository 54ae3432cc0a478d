#version 320 es
// Glyph quads of the symbology: positions in pixels (origin top-left) and atlas
// coordinates (v down, as the atlas bitmap is stored).
precision highp float;
layout(location = 0) in vec2 a_position_px;
layout(location = 1) in vec2 a_uv;
uniform vec2 u_viewport_px;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  vec2 ndc = vec2(a_position_px.x / u_viewport_px.x * 2.0 - 1.0,
                  1.0 - a_position_px.y / u_viewport_px.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
}
