#version 330 core
noperspective in float v_across;
flat in vec3 v_colour;
uniform vec4 u_color;      // alpha
uniform float u_width;
uniform int u_hard_edge;   // 1: no anti-aliased rim, so overlapping line sets never blend into a new colour
uniform float u_outline;   // pixels of dark rim on each side (0: none): cuts read as tubes over any colour
out vec4 frag_color;
void main() {
  float d = abs(v_across), hw = 0.5 * u_width;
  float a = u_hard_edge == 1 ? step(d, hw) : 1.0 - smoothstep(hw - 0.5, hw + 0.5, d);
  if (a <= 0.0) discard;
  vec3 c = v_colour;
  if (u_outline > 0.0) {
    float t = d / max(hw - u_outline, 1e-3);
    c *= 1.0 - 0.25 * min(t * t, 1.0);  // a little darker towards the sides, like a lit tube
    c = mix(c, vec3(0.04, 0.04, 0.05), smoothstep(hw - u_outline - 0.5, hw - u_outline + 0.5, d));
  }
  frag_color = vec4(c, u_color.a * a);
}
