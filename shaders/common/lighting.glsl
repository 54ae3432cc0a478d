// Lambert diffuse with a sky ambient term: the plain local illumination the
// feature-emphasis passes build on. sun_dir points towards the sun.
vec3 lambert(vec3 albedo, vec3 normal, vec3 sun_dir, float ambient) {
  float diffuse = max(dot(normalize(normal), sun_dir), 0.0);
  return albedo * (ambient + (1.0 - ambient) * diffuse);
}
