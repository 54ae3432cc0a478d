#version 320 es
// Sky gradient by elevation angle of the view ray: the horizon stays where it
// really is under any attitude, which a flat clear colour cannot show.
precision highp float;
in vec2 v_ndc;
uniform mat4 u_inverse_view_projection;
uniform vec3 u_zenith_colour;
uniform vec3 u_haze_colour;
layout(location = 0) out vec4 o_colour;
void main() {
  vec4 far_point = u_inverse_view_projection * vec4(v_ndc, 1.0, 1.0);
  vec3 ray = normalize(far_point.xyz / far_point.w);
  float elevation = clamp(ray.z, -1.0, 1.0);
  float t = pow(clamp(elevation, 0.0, 1.0), 0.45);
  // Below the horizon (beyond the meshed terrain) stay at the haze colour the
  // terrain fades into, darkening slowly towards the nadir, so no band shows.
  vec3 below = mix(u_haze_colour, u_haze_colour * 0.75, clamp(-elevation * 3.0, 0.0, 1.0));
  o_colour = vec4(elevation >= 0.0 ? mix(u_haze_colour, u_zenith_colour, t) : below, 1.0);
}
