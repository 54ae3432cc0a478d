#version 320 es
// The forward frame's 3D scene, drawn at a scale of the output (dynamic
// resolution), filled up to the output: bilinear, then a light unsharp mask
// from the four diagonal half-texel neighbours (each one bilinear fetch, so
// five fetches cover a 4x4 footprint) that gives back the contrast of edges
// and grid lines the bilinear filter spreads.
precision highp float;
precision highp sampler2D;

in vec2 v_uv;
uniform sampler2D u_scene;   // linear filtering
uniform vec2 u_scene_texel;  // 1 / scene size
uniform float u_sharpness;   // 0 = plain bilinear

layout(location = 0) out vec4 o_colour;

void main() {
  vec3 c = texture(u_scene, v_uv).rgb;
  vec2 d = 0.5 * u_scene_texel;
  vec3 around = texture(u_scene, v_uv + vec2(d.x, d.y)).rgb + texture(u_scene, v_uv + vec2(-d.x, d.y)).rgb +
                texture(u_scene, v_uv + vec2(d.x, -d.y)).rgb + texture(u_scene, v_uv + vec2(-d.x, -d.y)).rgb;
  o_colour = vec4(clamp(c + u_sharpness * (c - 0.25 * around), 0.0, 1.0), 1.0);
}
