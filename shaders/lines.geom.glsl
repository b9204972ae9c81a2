#version 330 core
// Thick lines: each segment becomes a screen-aligned quad u_width pixels wide (plus one pixel of
// anti-aliasing fringe), extended by half the width at both ends so consecutive segments join.
// Core contexts cap glLineWidth at 1. A small depth bias keeps lines in front of their surface.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport;
uniform float u_width;       // pixels
uniform float u_depth_bias;  // in NDC depth units, towards the eye

noperspective out float g_across;  // signed pixels from the centre line

void main() {
  vec4 p0 = gl_in[0].gl_Position, p1 = gl_in[1].gl_Position;
  // Clip to the near plane so a segment crossing the eye does not explode.
  if (p0.w < 1e-5 && p1.w < 1e-5) return;
  if (p0.w < 1e-5) p0 = mix(p1, p0, (p1.w - 1e-5) / (p1.w - p0.w));
  if (p1.w < 1e-5) p1 = mix(p0, p1, (p0.w - 1e-5) / (p0.w - p1.w));
  vec2 s0 = 0.5 * u_viewport * (p0.xy / p0.w), s1 = 0.5 * u_viewport * (p1.xy / p1.w);
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x);
  float hw = 0.5 * u_width + 1.0;
  vec2 ext = dir * (0.5 * u_width);
  vec2 off[4] = vec2[4](-ext + nrm * hw, -ext - nrm * hw, ext + nrm * hw, ext - nrm * hw);
  float across[4] = float[4](hw, -hw, hw, -hw);
  for (int i = 0; i < 4; ++i) {
    vec4 p = i < 2 ? p0 : p1;
    vec2 s = (i < 2 ? s0 : s1) + off[i];
    float z = p.z / p.w - u_depth_bias;
    gl_Position = vec4(s / (0.5 * u_viewport) * p.w, z * p.w, p.w);
    g_across = across[i];
    EmitVertex();
  }
  EndPrimitive();
}
