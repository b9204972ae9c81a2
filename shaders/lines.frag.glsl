#version 330 core
noperspective in float g_across;
uniform vec4 u_color;
uniform float u_width;
uniform int u_hard_edge;  // 1: no anti-aliased rim, so overlapping line sets never blend into a new colour
out vec4 frag_color;
void main() {
  float a = u_hard_edge == 1 ? step(abs(g_across), 0.5 * u_width)
                             : 1.0 - smoothstep(0.5 * u_width - 0.5, 0.5 * u_width + 0.5, abs(g_across));
  if (a <= 0.0) discard;
  frag_color = vec4(u_color.rgb, u_color.a * a);
}
