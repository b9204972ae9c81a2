#version 330 core
// Thin lines (the edge classes): GL_LINES of one pixel, one primitive per segment and no fragment
// work beyond the colour, which is what software OpenGL draws cheapest. The same small depth bias
// as the thick lines keeps them in front of their surface.
layout(location = 0) in vec3 a_position;
uniform mat4 u_mvp;          // projection * model-view
uniform float u_depth_bias;  // in NDC depth units, towards the eye
void main() {
  vec4 p = u_mvp * vec4(a_position, 1.0);
  p.z -= u_depth_bias * p.w;
  gl_Position = p;
}
