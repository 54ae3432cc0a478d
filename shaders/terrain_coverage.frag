#version 320 es
// Terrain coverage: one output texel per cell of the frame, r = share of the
// cell's pixels on terrain whose DEM source was a void (the material's void
// flag), g = share on the sea drawn beyond the terrain (common/sea.glsl),
// sampled on an 8x8 grid per cell. passes/terrain_coverage_pass.cpp
// reads it back; display/include/svs/display/terrain_coverage.h explains why.
precision highp float;
precision highp sampler2D;

uniform sampler2D u_material;  // r AO, g sun visibility, b void flag, a 1 terrain / 0.5 the sea beyond / 0 sky
uniform ivec2 u_size_px;       // G-buffer size
uniform bool u_packed;         // u_material is the forward frame's colour: a = (layer + 4 void + 8 beyond + 16 t) / 255

layout(location = 0) out vec4 o_share;

const int kSamples = 8;

void main() {
  ivec2 cell = ivec2(gl_FragCoord.xy);  // 32x24 target, row 0 at the bottom like the G-buffer
  ivec2 cells = ivec2(32, 24);
  ivec2 lo = cell * u_size_px / cells;
  ivec2 hi = (cell + 1) * u_size_px / cells;
  vec2 span = vec2(hi - lo);
  float hits = 0.0, beyond = 0.0;
  for (int j = 0; j < kSamples; ++j) {
    for (int i = 0; i < kSamples; ++i) {
      ivec2 p = lo + ivec2((vec2(float(i), float(j)) + 0.5) * span / float(kSamples));
      vec4 m = texelFetch(u_material, clamp(p, ivec2(0), u_size_px - 1), 0);
      float bits = floor(m.a * 255.0 + 0.5);
      bool void_terrain = u_packed ? mod(floor(bits / 4.0), 2.0) > 0.5 : (m.a > 0.75 && m.b > 0.5);
      bool beyond_terrain = u_packed ? mod(floor(bits / 8.0), 2.0) > 0.5 : (m.a > 0.25 && m.a < 0.75);
      hits += void_terrain ? 1.0 : 0.0;
      beyond += beyond_terrain ? 1.0 : 0.0;
    }
  }
  o_share = vec4(vec2(hits, beyond) / float(kSamples * kSamples), 0.0, 1.0);
}
