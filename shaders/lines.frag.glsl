#version 330 core
noperspective in float g_across;
uniform vec4 u_color;
uniform float u_width;
out vec4 frag_color;
void main() {
  float a = 1.0 - smoothstep(0.5 * u_width - 0.5, 0.5 * u_width + 0.5, abs(g_across));
  if (a <= 0.0) discard;
  frag_color = vec4(u_color.rgb, u_color.a * a);
}
