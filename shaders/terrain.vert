#version 320 es
// Terrain vertices are ENU metres relative to their mesh origin; the CPU sends
// (mesh origin - eye) computed in double, so positions reach the GPU relative to
// the eye and float precision is spent where the viewer is.
precision highp float;

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_height_m;
layout(location = 3) in float a_void;

uniform mat4 u_view_projection;   // rotation-only view (eye at origin) * projection
uniform vec3 u_origin_minus_eye;  // metres, scene ENU

out vec3 v_normal;
out float v_height_m;
out float v_void;
out float v_distance_m;

void main() {
  vec3 eye_relative = a_position + u_origin_minus_eye;
  v_normal = a_normal;
  v_height_m = a_height_m;
  v_void = a_void;
  v_distance_m = length(eye_relative);
  gl_Position = u_view_projection * vec4(eye_relative, 1.0);
}
