#version 330 core
// Surface vertex: per-corner attributes (position, shading normal, geodesic distance, UV, face
// stretch). In the UV view (u_uv_layout = 1) the vertex is placed at its UV instead. The wireframe
// needs no geometry stage: drawn per corner (3 vertices per face, glDrawArrays), corner k of a face
// is vertex k mod 3 and carries the k-th unit barycentric; the fragment shader measures the pixel
// distance to the edges from their screen-space derivatives.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_distance;
layout(location = 3) in vec2 a_uv;
layout(location = 4) in float a_stretch;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform int u_uv_layout;
uniform int u_orthographic;

#define HCUT_NEEDS_DISTANCE (HCUT_COLOR == 1 || HCUT_ISOLINES)
// Only what the variant reads is interpolated (each varying costs per pixel on software OpenGL).
// HCUT_ONE_SIDED: back faces are culled, so only the front side's lighting is needed, and it shares
// one vec3 with the distance (software OpenGL sets up each varying slot of every triangle).
out FragData {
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
} v_out;

// x^48 by squaring (cheaper than pow's exp and log in software).
float pow48(float x) {
  float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
  return x16 * x16 * x16;
}

void main() {
  vec4 p = (u_uv_layout == 1) ? vec4(a_uv, 0.0, 1.0) : vec4(a_position, 1.0);
  vec4 vp = u_model_view * p;
#if HCUT_NEEDS_DISTANCE && !(HCUT_ONE_SIDED && HCUT_LIGHTING)
  v_out.distance = a_distance;
#endif
#if HCUT_COLOR == 2
  v_out.uv = a_uv;
#endif
#if HCUT_COLOR == 3
  v_out.stretch = a_stretch;
#endif
#if HCUT_WIREFRAME
  int k = gl_VertexID % 3;
  v_out.bary = vec3(k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0);
#endif
  // Headlight Blinn-Phong per vertex (software OpenGL pays for every per-pixel pow and normalize;
  // shading normals are smooth, so the interpolated terms look the same): slightly above the eye so
  // silhouettes keep some shape; both sides, the fragment picks by facing.
#if HCUT_LIGHTING
  vec3 n = normalize(mat3(u_model_view) * a_normal);
  vec3 to_eye = u_orthographic == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-vp.xyz);
  vec3 l = normalize(to_eye + vec3(0.0, 0.35, 0.0));
  vec3 h = normalize(l + to_eye);
  float nl = dot(n, l), nh = dot(n, h);
#if HCUT_ONE_SIDED
  v_out.distance_light = vec3(a_distance, max(nl, 0.0), pow48(max(nh, 0.0)));
#else
  v_out.light = vec4(max(nl, 0.0), pow48(max(nh, 0.0)), max(-nl, 0.0), pow48(max(-nh, 0.0)));
#endif
#endif
  gl_Position = u_projection * vp;
}
