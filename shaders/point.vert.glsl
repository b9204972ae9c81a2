#version 330 core
// Markers: v_s, the suggest-v_s candidates; point sprites.
layout(location = 0) in vec3 a_position;
uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform float u_size;
uniform float u_depth_bias;
void main() {
  vec4 p = u_projection * (u_model_view * vec4(a_position, 1.0));
  p.z -= u_depth_bias * p.w;
  gl_Position = p;
  gl_PointSize = u_size;
}
