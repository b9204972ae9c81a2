#version 330 core
// Surface vertex: per-corner attributes (position, shading normal, geodesic distance, UV, face
// stretch). In the UV view (u_uv_layout = 1) the vertex is placed at its UV instead.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_distance;
layout(location = 3) in vec2 a_uv;
layout(location = 4) in float a_stretch;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform int u_uv_layout;

#ifdef HCUT_NO_GEOMETRY_STAGE
// Without wireframe the geometry stage is skipped (it is costly on software OpenGL): feed the
// fragment shader directly, with edges "infinitely" far.
out FragData {
  vec3 view_pos;
  vec3 view_normal;
  float distance;
  vec2 uv;
  float stretch;
  noperspective vec3 edge_px;
} v_out;
#else
out VertexData {
  vec3 view_pos;
  vec3 view_normal;
  float distance;
  vec2 uv;
  float stretch;
} v_out;
#endif

void main() {
  vec4 p = (u_uv_layout == 1) ? vec4(a_uv, 0.0, 1.0) : vec4(a_position, 1.0);
  vec4 vp = u_model_view * p;
  v_out.view_pos = vp.xyz;
  v_out.view_normal = mat3(u_model_view) * a_normal;
  v_out.distance = a_distance;
  v_out.uv = a_uv;
  v_out.stretch = a_stretch;
#ifdef HCUT_NO_GEOMETRY_STAGE
  v_out.edge_px = vec3(1e6);
#endif
  gl_Position = u_projection * vp;
}
