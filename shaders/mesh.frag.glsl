// (#version and colormap.glsl are prepended by the program loader.)
// Surface shading: headlight Blinn-Phong, back faces in their own colour, and a colour mode:
// plain, geodesic distance with anti-aliased isolines, UV checkerboard, or per-face stretch.
#define HCUT_NEEDS_DISTANCE (HCUT_COLOR == 1 || HCUT_ISOLINES)
// Only what the variant reads is interpolated (each varying costs per pixel on software OpenGL).
in FragData {
#if HCUT_ONE_SIDED && HCUT_LIGHTING
  vec3 distance_light;  // geodesic distance (or unused), diffuse, specular
#elif HCUT_NEEDS_DISTANCE
  float distance;
#endif
#if HCUT_COLOR == 2
  vec2 uv;
#endif
#if HCUT_COLOR == 3
  flat float stretch;  // per face: the same at its three corners
#endif
#if HCUT_WIREFRAME
  noperspective vec3 bary;
#endif
#if HCUT_LIGHTING && !HCUT_ONE_SIDED
  vec4 light;  // diffuse and specular terms for the front side (xy) and the back side (zw)
#endif
#if !(HCUT_NEEDS_DISTANCE || HCUT_COLOR == 2 || HCUT_COLOR == 3 || HCUT_WIREFRAME || HCUT_LIGHTING)
  float unused;  // GLSL has no empty blocks: the unlit plain surface without isolines (a UV view)
#endif
} f_in;

uniform vec3 u_base_color;
uniform vec3 u_back_color;
uniform float u_max_distance;
uniform float u_iso_spacing;    // distance between isolines (model units)
uniform float u_iso_width;      // pixels
uniform float u_wire_width;     // pixels
uniform float u_checker_count;  // squares per UV unit
uniform float u_stretch_max;    // top of the stretch colour scale

out vec4 frag_color;

// Coverage of a line of half width hw (pixels) at distance d (pixels): a one-pixel smooth edge.
float line_coverage(float d, float hw) { return 1.0 - smoothstep(hw - 0.5, hw + 0.5, d); }

// Specialised at compile time (HCUT_COLOR 0-3, HCUT_LIGHTING, HCUT_ISOLINES, HCUT_WIREFRAME,
// HCUT_ONE_SIDED: one program per combination, see renderer.cpp): software OpenGL runs both sides of
// a branch under a mask, so a uniform switch would pay for every mode on every pixel.
void main() {
  vec3 color = u_base_color;
#if HCUT_ONE_SIDED && HCUT_LIGHTING
  float distance = f_in.distance_light.x;
#elif HCUT_NEEDS_DISTANCE
  float distance = f_in.distance;
#endif
#if HCUT_NEEDS_DISTANCE
  bool reached = distance >= 0.0;
#endif
#if HCUT_COLOR == 1
  color = reached ? distance_colormap(distance / max(u_max_distance, 1e-30)) : vec3(0.45);
#elif HCUT_COLOR == 2
  vec2 c = floor(f_in.uv * u_checker_count);
  color = mod(c.x + c.y, 2.0) < 1.0 ? vec3(0.92) : vec3(0.25, 0.28, 0.34);
#elif HCUT_COLOR == 3
  color = f_in.stretch < 0.0 ? vec3(0.45) : stretch_colormap((f_in.stretch - 1.0) / max(u_stretch_max - 1.0, 1e-6));
#endif
#if HCUT_LIGHTING && HCUT_ONE_SIDED
  vec2 t = f_in.distance_light.yz;  // only front faces are drawn
  color = color * (0.28 + 0.72 * t.x) + vec3(0.12 * t.y);
#elif HCUT_LIGHTING
  bool front = gl_FrontFacing;
  if (!front) color = u_back_color;
  vec2 t = front ? f_in.light.xy : f_in.light.zw;
  color = color * (0.28 + 0.72 * t.x) + vec3(0.12 * t.y);
#endif
#if HCUT_ISOLINES
  float d = distance / u_iso_spacing;
  float w = max(fwidth(d), 1e-6);
  float to_line_px = abs(fract(d + 0.5) - 0.5) / w;
  if (reached) color = mix(color, vec3(0.05, 0.05, 0.08), 0.85 * line_coverage(to_line_px, 0.5 * u_iso_width));
#endif
#if HCUT_WIREFRAME
  vec3 px = f_in.bary / max(fwidth(f_in.bary), vec3(1e-6));  // pixels to each edge
  float e = min(px.x, min(px.y, px.z));
  color = mix(color, vec3(0.08, 0.08, 0.10), 0.7 * line_coverage(e, 0.5 * u_wire_width));
#endif
  frag_color = vec4(color, 1.0);
}
