#version 330 core
// A disc of colour u_fill with a black ring, anti-aliased.
uniform float u_size;
uniform vec3 u_fill;
out vec4 frag_color;
void main() {
  float r = length(gl_PointCoord - vec2(0.5)) * u_size;  // pixels from the centre
  float outer = 0.5 * u_size - 0.5;
  float alpha = 1.0 - smoothstep(outer - 1.0, outer, r);
  if (alpha <= 0.0) discard;
  vec3 c = mix(u_fill, vec3(0.0), smoothstep(outer - 4.0, outer - 3.0, r));
  frag_color = vec4(c, alpha);
}
