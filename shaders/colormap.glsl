// Shared colour maps (prepended to shaders that use them). Keep in sync with src/viewer/colormap.cpp.
// Distance map: deep violet -> indigo -> teal -> sea green -> cream; it avoids the edge palette's
// saturated green, blue, red and yellow so the lines stay readable on top of it.
vec3 distance_colormap(float t) {
  const vec3 c0 = vec3(0.19, 0.07, 0.35);
  const vec3 c1 = vec3(0.26, 0.30, 0.62);
  const vec3 c2 = vec3(0.25, 0.58, 0.68);
  const vec3 c3 = vec3(0.55, 0.80, 0.72);
  const vec3 c4 = vec3(0.94, 0.97, 0.88);
  t = clamp(t, 0.0, 1.0) * 4.0;  // piecewise linear, without branches (masked on software OpenGL)
  vec3 c = mix(c0, c1, clamp(t, 0.0, 1.0));
  c = mix(c, c2, clamp(t - 1.0, 0.0, 1.0));
  c = mix(c, c3, clamp(t - 2.0, 0.0, 1.0));
  return mix(c, c4, clamp(t - 3.0, 0.0, 1.0));
}
// Stretch map: 1 (ideal) white -> orange -> dark magenta at the top of the scale.
vec3 stretch_colormap(float t) {
  const vec3 s0 = vec3(0.97, 0.97, 0.95);
  const vec3 s1 = vec3(0.98, 0.62, 0.25);
  const vec3 s2 = vec3(0.50, 0.05, 0.40);
  t = clamp(t, 0.0, 1.0) * 2.0;
  return mix(mix(s0, s1, clamp(t, 0.0, 1.0)), s2, clamp(t - 1.0, 0.0, 1.0));
}
