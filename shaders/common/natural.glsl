// "Natural" colouring: lowland green, forest, alpine meadow, rock, snow, with
// slope pushing towards rock (steep faces hold no vegetation or snow).
vec3 natural_colour(float height_m, float slope_cos) {
  vec3 lowland = vec3(0.45, 0.62, 0.33);
  vec3 forest = vec3(0.32, 0.50, 0.27);
  vec3 meadow = vec3(0.62, 0.64, 0.40);
  vec3 rock = vec3(0.58, 0.54, 0.50);
  vec3 snow = vec3(0.94, 0.95, 0.98);
  vec3 c = mix(lowland, forest, smoothstep(200.0, 700.0, height_m));
  c = mix(c, meadow, smoothstep(1500.0, 2000.0, height_m));
  c = mix(c, rock, smoothstep(2100.0, 2600.0, height_m));
  float steep = 1.0 - smoothstep(0.70, 0.85, slope_cos);
  c = mix(c, rock, steep);
  float snow_line = 2900.0 + 500.0 * steep;
  return mix(c, snow, smoothstep(snow_line, snow_line + 250.0, height_m));
}
