// The forward terrain's aerial perspective per vertex (SVS_AERIAL_PER_VERTEX,
// set by display/src/passes/forward_frame.cpp when the aerial pass runs in
// the terrain's fragment): the transmittance and the toned in-scattered light
// of the eye-to-vertex ray, interpolated over the triangle. Both vary slowly
// over a triangle (the chunked LOD's are a pixel or two on screen, the grid
// mesh's large ones lie near, where the haze is faint); per pixel they cost
// two table lookups and the phase functions, about a quarter of the terrain's
// fragment work on llvmpipe (docs/performance.md).
//
// The uniforms have the fused aerial pass's names (fused_pass.cpp prefixes a
// pass's uniforms with "aerial_"), so the pass's own uniform setter sets them
// for this stage too.
uniform highp sampler2D aerial_u_inscatter;
uniform highp sampler2D aerial_u_transmittance;
uniform vec3 aerial_u_sun_direction;
uniform float aerial_u_sun_intensity;
uniform float aerial_u_exposure;
uniform float aerial_u_max_distance_m;
uniform float aerial_u_mie_g;

out vec3 v_aerial_transmittance;
out vec3 v_aerial_inscatter;

#include "common/aerial.glsl"

void aerial_per_vertex(vec3 eye_relative) {
  float d = length(eye_relative);
  vec3 ray = eye_relative / max(d, 1.0e-3);
  vec2 lut = vec2(aerial_elevation_coord(ray.z), aerial_distance_coord(d, aerial_u_max_distance_m));
  v_aerial_transmittance = textureLod(aerial_u_transmittance, lut, 0.0).rgb;
  v_aerial_inscatter = aerial_tone(aerial_scattered(textureLod(aerial_u_inscatter, lut, 0.0),
                                                    dot(ray, aerial_u_sun_direction), aerial_u_mie_g,
                                                    aerial_u_sun_intensity), aerial_u_exposure);
}
