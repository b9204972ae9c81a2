#version 330 core
// Thick lines without a geometry stage (software OpenGL pays dearly for one): each segment is one
// instance of a 4-vertex triangle strip, a screen-aligned quad u_width pixels wide (plus one pixel of
// anti-aliasing fringe), extended by half the width at both ends so consecutive segments join. Core
// contexts cap glLineWidth at 1. A small depth bias keeps lines in front of their surface.
layout(location = 0) in vec3 a_p0;      // per instance: the segment's end points
layout(location = 1) in vec3 a_p1;
layout(location = 2) in vec3 a_colour;  // per instance, or the constant u_color when no array is bound

uniform mat4 u_mvp;  // projection * model-view, once per draw instead of twice per vertex
uniform vec2 u_viewport;     // pixels
uniform float u_width;       // pixels
uniform float u_depth_bias;  // in NDC depth units, towards the eye
uniform int u_per_segment_colour;
uniform vec4 u_color;

noperspective out float v_across;  // signed pixels from the centre line
flat out vec3 v_colour;

void main() {
  vec4 p0 = u_mvp * vec4(a_p0, 1.0);
  vec4 p1 = u_mvp * vec4(a_p1, 1.0);
  v_colour = u_per_segment_colour == 1 ? a_colour : u_color.rgb;
  v_across = 0.0;
  if (p0.w < 1e-5 && p1.w < 1e-5) {  // wholly behind the eye: outside the clip volume
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  // Clip to the near plane so a segment crossing the eye does not explode.
  if (p0.w < 1e-5) p0 = mix(p1, p0, (p1.w - 1e-5) / (p1.w - p0.w));
  if (p1.w < 1e-5) p1 = mix(p0, p1, (p0.w - 1e-5) / (p0.w - p1.w));
  vec2 s0 = 0.5 * u_viewport * (p0.xy / p0.w), s1 = 0.5 * u_viewport * (p1.xy / p1.w);
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x);
  float hw = 0.5 * u_width + 1.0;
  bool far_end = gl_VertexID >= 2;
  float side = (gl_VertexID & 1) == 0 ? 1.0 : -1.0;
  vec4 p = far_end ? p1 : p0;
  vec2 s = (far_end ? s1 + dir * (0.5 * u_width) : s0 - dir * (0.5 * u_width)) + nrm * (hw * side);
  float z = p.z / p.w - u_depth_bias;
  gl_Position = vec4(s / (0.5 * u_viewport) * p.w, z * p.w, p.w);
  v_across = hw * side;
}
