// "Natural" colouring: lowland green, forest, alpine meadow, rock, snow, with
// slope pushing towards rock (steep faces hold no vegetation or snow).
vec3 natural_colour(float height_m, float slope_cos) {
  vec3 lowland = vec3(0.36, 0.52, 0.27);
  vec3 forest = vec3(0.22, 0.38, 0.20);
  vec3 meadow = vec3(0.52, 0.56, 0.34);
  vec3 rock = vec3(0.50, 0.47, 0.44);
  vec3 snow = vec3(0.94, 0.95, 0.98);
  vec3 c = mix(lowland, forest, smoothstep(200.0, 700.0, height_m));
  c = mix(c, meadow, smoothstep(1500.0, 2000.0, height_m));
  c = mix(c, rock, smoothstep(2100.0, 2600.0, height_m));
  float steep = 1.0 - smoothstep(0.70, 0.85, slope_cos);
  c = mix(c, rock, steep);
  float snow_line = 2900.0 + 500.0 * steep;
  return mix(c, snow, smoothstep(snow_line, snow_line + 250.0, height_m));
}
