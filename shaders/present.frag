#version 320 es
// Copies the post-processed colour into the output framebuffer.
precision mediump float;
precision mediump sampler2D;
in vec2 v_uv;
uniform sampler2D u_colour;
layout(location = 0) out vec4 o_colour;
void main() { o_colour = vec4(texelFetch(u_colour, ivec2(gl_FragCoord.xy), 0).rgb, 1.0); }
