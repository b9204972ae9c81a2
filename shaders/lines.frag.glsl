// (#version and the defines are prepended by the program loader.)
// Specialised at compile time (see renderer.cpp): HCUT_HARD_EDGE 1: no anti-aliased rim, so
// overlapping line sets never blend into a new colour; HCUT_OUTLINE 1: a dark rim of u_outline pixels
// on each side (cuts read as tubes over any colour). Software OpenGL runs both sides of a uniform
// branch under a mask, so each variant pays only for what it draws.
noperspective in float v_across;
flat in vec3 v_colour;
uniform vec4 u_color;  // alpha
uniform float u_width;
uniform float u_outline;
out vec4 frag_color;
void main() {
  float d = abs(v_across), hw = 0.5 * u_width;
#if HCUT_HARD_EDGE
  if (d > hw) discard;
  float a = 1.0;
#else
  float a = 1.0 - smoothstep(hw - 0.5, hw + 0.5, d);
  if (a <= 0.0) discard;
#endif
  vec3 c = v_colour;
#if HCUT_OUTLINE
  float t = d / max(hw - u_outline, 1e-3);
  c *= 1.0 - 0.25 * min(t * t, 1.0);  // a little darker towards the sides, like a lit tube
  c = mix(c, vec3(0.04, 0.04, 0.05), smoothstep(hw - u_outline - 0.5, hw - u_outline + 0.5, d));
#endif
  frag_color = vec4(c, u_color.a * a);
}
