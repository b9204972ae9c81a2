// (#version and colormap.glsl are prepended by the program loader.)
// Surface shading: headlight Blinn-Phong, back faces in their own colour, and a colour mode:
// plain, geodesic distance with anti-aliased isolines, UV checkerboard, or per-face stretch.
in FragData {
  vec3 view_pos;
  vec3 view_normal;
  float distance;
  vec2 uv;
  float stretch;
  noperspective vec3 bary;
} f_in;

uniform int u_color_mode;       // 0 plain, 1 distance, 2 checkerboard, 3 stretch
uniform int u_lighting;         // 0 in the UV view
uniform int u_orthographic;
uniform vec3 u_base_color;
uniform vec3 u_back_color;
uniform float u_max_distance;
uniform int u_isolines;
uniform float u_iso_spacing;    // distance between isolines (model units)
uniform float u_iso_width;      // pixels
uniform int u_wireframe;        // only with per-corner drawing (the barycentrics need it)
uniform float u_wire_width;     // pixels
uniform float u_checker_count;  // squares per UV unit
uniform float u_stretch_max;    // top of the stretch colour scale

out vec4 frag_color;

// Coverage of a line of half width hw (pixels) at distance d (pixels): a one-pixel smooth edge.
float line_coverage(float d, float hw) { return 1.0 - smoothstep(hw - 0.5, hw + 0.5, d); }

void main() {
  vec3 color = u_base_color;
  bool reached = f_in.distance >= 0.0;
  if (u_color_mode == 1) {
    color = reached ? distance_colormap(f_in.distance / max(u_max_distance, 1e-30)) : vec3(0.45);
  } else if (u_color_mode == 2) {
    vec2 c = floor(f_in.uv * u_checker_count);
    color = mod(c.x + c.y, 2.0) < 1.0 ? vec3(0.92) : vec3(0.25, 0.28, 0.34);
  } else if (u_color_mode == 3) {
    color = f_in.stretch < 0.0 ? vec3(0.45)
                               : stretch_colormap((f_in.stretch - 1.0) / max(u_stretch_max - 1.0, 1e-6));
  }
  bool front = gl_FrontFacing;
  if (!front && u_lighting == 1) color = u_back_color;

  if (u_lighting == 1) {
    vec3 n = normalize(f_in.view_normal);
    if (!front) n = -n;
    vec3 to_eye = u_orthographic == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-f_in.view_pos);
    // Headlight slightly above the eye so silhouettes keep some shape.
    vec3 l = normalize(to_eye + vec3(0.0, 0.35, 0.0));
    float diffuse = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, normalize(l + to_eye)), 0.0), 48.0);
    color = color * (0.28 + 0.72 * diffuse) + vec3(0.12 * spec);
  }

  if (u_isolines == 1 && reached && u_iso_spacing > 0.0) {
    float d = f_in.distance / u_iso_spacing;
    float w = max(fwidth(d), 1e-6);
    float to_line_px = abs(fract(d + 0.5) - 0.5) / w;
    color = mix(color, vec3(0.05, 0.05, 0.08), 0.85 * line_coverage(to_line_px, 0.5 * u_iso_width));
  }
  if (u_wireframe == 1) {
    vec3 px = f_in.bary / max(fwidth(f_in.bary), vec3(1e-6));  // pixels to each edge
    float e = min(px.x, min(px.y, px.z));
    color = mix(color, vec3(0.08, 0.08, 0.10), 0.7 * line_coverage(e, 0.5 * u_wire_width));
  }
  frag_color = vec4(color, 1.0);
}
