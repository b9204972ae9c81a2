#version 330 core
// Passes each triangle through and adds, per corner, its screen-space distance (pixels) to the
// three edges, so the fragment shader can draw an anti-aliased wireframe of any width (glLineWidth
// above 1 does not exist in a core context).
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

uniform vec2 u_viewport;  // pixels

in VertexData {
  vec3 view_pos;
  vec3 view_normal;
  float distance;
  vec2 uv;
  float stretch;
} v_in[];

out FragData {
  vec3 view_pos;
  vec3 view_normal;
  float distance;
  vec2 uv;
  float stretch;
  noperspective vec3 edge_px;  // distance to the edge opposite each corner
} g_out;

void main() {
  vec2 s[3];
  for (int i = 0; i < 3; ++i) {
    // Corners behind the eye would give nonsense; clamp w so the wireframe just fades there.
    float w = max(gl_in[i].gl_Position.w, 1e-6);
    s[i] = 0.5 * u_viewport * (gl_in[i].gl_Position.xy / w);
  }
  vec2 e0 = s[2] - s[1], e1 = s[0] - s[2], e2 = s[1] - s[0];
  float twice_area = abs(e1.x * e2.y - e1.y * e2.x);
  // Height of the triangle over each edge = distance of the opposite corner to it.
  vec3 h = vec3(twice_area / max(length(e0), 1e-6), twice_area / max(length(e1), 1e-6),
                twice_area / max(length(e2), 1e-6));
  for (int i = 0; i < 3; ++i) {
    g_out.view_pos = v_in[i].view_pos;
    g_out.view_normal = v_in[i].view_normal;
    g_out.distance = v_in[i].distance;
    g_out.uv = v_in[i].uv;
    g_out.stretch = v_in[i].stretch;
    g_out.edge_px = vec3(i == 0 ? h.x : 0.0, i == 1 ? h.y : 0.0, i == 2 ? h.z : 0.0);
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
