#version 330 core
// Thick lines without a geometry stage (software OpenGL pays dearly for one) and without instancing
// (it runs its vertex pipeline once per instance): segment i is vertices 6i..6i+5 of one draw, two
// triangles of a screen-aligned quad u_width pixels wide (plus the anti-aliased rim's fringe),
// extended by half the width at both ends so consecutive segments join. Each vertex fetches the
// segment's end points (and colour) from texture buffers, one float per texel. Core contexts cap
// glLineWidth at 1. A small depth bias keeps lines in front of their surface.
uniform samplerBuffer u_points;   // point j: texels 3j..3j+2; segment i: points 2i and 2i + 1
uniform samplerBuffer u_colours;  // segment i: texels 3i..3i+2 (read only with u_per_segment_colour)

uniform mat4 u_mvp;  // projection * model-view, once per draw instead of twice per vertex
uniform vec2 u_viewport;     // pixels
uniform float u_width;       // pixels
uniform float u_fringe;      // pixels beyond the half width on each side
uniform float u_depth_bias;  // in NDC depth units, towards the eye
uniform int u_per_segment_colour;
uniform vec4 u_color;

noperspective out float v_across;  // signed pixels from the centre line
flat out vec3 v_colour;

vec3 fetch3(samplerBuffer b, int texel) {
  return vec3(texelFetch(b, texel).r, texelFetch(b, texel + 1).r, texelFetch(b, texel + 2).r);
}

void main() {
  int segment = gl_VertexID / 6;
  // The quad's corners in triangle-strip order (0, 1, 2), (2, 1, 3): 0 and 1 at the near end.
  int corner = gl_VertexID - 6 * segment;
  corner = corner < 3 ? corner : corner == 3 ? 2 : corner == 4 ? 1 : 3;
  vec4 p0 = u_mvp * vec4(fetch3(u_points, 6 * segment), 1.0);
  vec4 p1 = u_mvp * vec4(fetch3(u_points, 6 * segment + 3), 1.0);
  v_colour = u_color.rgb;
  if (u_per_segment_colour == 1) v_colour = fetch3(u_colours, 3 * segment);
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
  // Half the quad's width: the line's and a fringe just wider than the pixels the fragment shader
  // keeps (lines.frag.glsl), so few pixels are shaded only to be discarded.
  float hw = 0.5 * u_width + u_fringe;
  bool far_end = corner >= 2;
  float side = (corner & 1) == 0 ? 1.0 : -1.0;
  vec4 p = far_end ? p1 : p0;
  vec2 s = (far_end ? s1 + dir * (0.5 * u_width) : s0 - dir * (0.5 * u_width)) + nrm * (hw * side);
  float z = p.z / p.w - u_depth_bias;
  gl_Position = vec4(s / (0.5 * u_viewport) * p.w, z * p.w, p.w);
  v_across = hw * side;
}
