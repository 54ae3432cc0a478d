// Hypsometric tint: elevation -> colour, a cartographic scale from lowland
// green through ochre and brown to rock grey and snow. Water (height <= 0.5 m)
// and voids ("unknown terrain", magenta-grey hatch) are handled by the caller.

// Water: DEM samples at sea level and the sea beyond the terrain (common/sea.glsl).
const vec3 kWater = vec3(0.16, 0.30, 0.52);

// Piecewise linear between the stops, written as a sum of clamped ramps (one
// per segment, telescoping to the same colours) rather than a search loop:
// no per-lane loop on a SIMD rasteriser.
vec3 hypsometric_colour(float height_m) {
  const int kStops = 7;
  const float kHeights[kStops] = float[kStops](0.0, 150.0, 500.0, 1000.0, 1700.0, 2500.0, 3400.0);
  const vec3 kColours[kStops] = vec3[kStops](
      vec3(0.33, 0.52, 0.28), vec3(0.45, 0.60, 0.32), vec3(0.70, 0.69, 0.42),
      vec3(0.66, 0.52, 0.33), vec3(0.55, 0.45, 0.38), vec3(0.62, 0.60, 0.58),
      vec3(0.95, 0.95, 0.97));
  vec3 c = kColours[0];
  for (int i = 1; i < kStops; ++i) {
    float t = clamp((height_m - kHeights[i - 1]) / (kHeights[i] - kHeights[i - 1]), 0.0, 1.0);
    c += (kColours[i] - kColours[i - 1]) * t;
  }
  return c;
}
