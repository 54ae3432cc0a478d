#version 320 es
// Text: the atlas holds FreeType's 8-bit coverage in the red channel, used as
// the alpha of the group's colour.
precision mediump float;
uniform sampler2D u_atlas;
uniform vec4 u_colour;
in vec2 v_uv;
layout(location = 0) out vec4 o_colour;
void main() {
  float coverage = texture(u_atlas, v_uv).r;
  o_colour = vec4(u_colour.rgb, u_colour.a * coverage);
}
