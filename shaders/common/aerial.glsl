// Aerial perspective from the single-scattering lookup tables
// (display/src/atmosphere.cpp): the tables' coordinates, the phase functions
// and the tone curve, shared by the aerial pass (aerial.frag, per pixel) and
// the forward terrain's vertex stage (common/aerial_vertex.glsl). Parameters,
// not uniforms: each caller passes its own (the fused aerial pass's uniforms
// carry a prefix).

const float kAerialPi = 3.14159265359;

float aerial_elevation_coord(float sin_elev) {  // must match atmosphere.cpp
  return 0.5 + 0.5 * sign(sin_elev) * sqrt(abs(sin_elev));
}
float aerial_distance_coord(float d, float max_distance_m) { return sqrt(clamp(d / max_distance_m, 0.0, 1.0)); }

// Rayleigh (rgb) and Mie (a) in-scattering to radiance, for the cosine mu of the angle to the sun.
vec3 aerial_scattered(vec4 s, float mu, float g, float sun_intensity) {
  float rayleigh_phase = 3.0 / (16.0 * kAerialPi) * (1.0 + mu * mu);
  float base = 1.0 + g * g - 2.0 * g * mu;  // x^1.5 as x * sqrt(x): no pow (exp2 + log2) per pixel
  float mie_phase = 3.0 / (8.0 * kAerialPi) * ((1.0 - g * g) * (1.0 + mu * mu)) / ((2.0 + g * g) * base * sqrt(base));
  return sun_intensity * (s.rgb * rayleigh_phase + vec3(s.a) * mie_phase);
}

vec3 aerial_tone(vec3 radiance, float exposure) { return 1.0 - exp(-exposure * radiance); }
