#include "mesh/polygon_soup.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <numeric>
#include <span>
#include <string>
#include <unordered_map>

#include "mesh/errors.h"
#include "mesh/triangulate_polygon.h"
#include "mesh/detail/halfedge_builder.h"
#include "mesh/detail/union_find.h"

namespace hcut {
namespace {

std::string list_vertices(const std::array<int, 3>& t) {
  return std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]);
}

// One triangle corner on an undirected edge: the triangle and whether it runs lo -> hi.
struct EdgeUse {
  uint64_t key;  // lo << 32 | hi
  int tri;
  bool forward;
};

// NaN, infinite and too large coordinates are refused.
void check_points(int nv, const PointAt& point, const std::function<void(const std::string&)>& fail) {
  for (int i = 0; i < nv; ++i) {
    const Vec3 p = point(i);
    for (int c = 0; c < 3; ++c) {
      const double x = p[c];
      if (std::isnan(x)) fail("vertex " + std::to_string(i) + " has a NaN coordinate");
      if (std::isinf(x)) fail("vertex " + std::to_string(i) + " has an infinite coordinate");
      // Areas are products of two coordinate differences and their squared norms of four: beyond
      // this bound they overflow (every length would read as inf, every angle as 0).
      if (std::fabs(x) > kMaxCoordinate) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "vertex %d has a coordinate of %.3g, too large (|coordinate| must be at most %.0e)", i, x,
                      kMaxCoordinate);
        fail(text);
      }
    }
  }
}

// Frees a vector's memory now: the validation's arrays go before the mesh is built, so that they and
// the halfedge builder's arrays are not all held at once.
template <typename T>
void release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

// Every triangle's three edge uses, ordered by (key, tri). A counting sort by the lower vertex
// (triangles in order, so each bucket is in triangle order already), then each bucket by the
// higher vertex, stably: the order of a comparison sort by (key, tri), since no two uses share both.
template <typename TriangleCorners>
std::vector<EdgeUse> sorted_edge_uses(int nv, int nt, const TriangleCorners& tri) {
  std::vector<int> start(static_cast<size_t>(nv) + 1, 0);
  std::vector<std::array<int, 3>> corners(nt);
  for (int t = 0; t < nt; ++t) {
    corners[t] = tri(t);
    for (int k = 0; k < 3; ++k) ++start[std::min(corners[t][k], corners[t][(k + 1) % 3]) + 1];
  }
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<EdgeUse> uses(3 * static_cast<size_t>(nt));
  std::vector<int> next(start.begin(), start.end() - 1);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = corners[t][k], b = corners[t][(k + 1) % 3];
      const uint64_t lo = std::min(a, b), hi = std::max(a, b);
      uses[next[lo]++] = {lo << 32 | hi, t, a < b};
    }
  for (int v = 0; v < nv; ++v)  // insertion sort: a bucket holds a vertex's few edges
    for (int i = start[v] + 1; i < start[v + 1]; ++i) {
      const EdgeUse u = uses[i];
      int j = i;
      for (; j > start[v] && uses[j - 1].key > u.key; --j) uses[j] = uses[j - 1];
      uses[j] = u;
    }
  return uses;
}

// Triangle t's corners, as given (TriangleCorners(t) -> std::array<int, 3>), and the input face it
// came from (FaceOrigin(t) -> int).
template <typename TriangleCorners, typename FaceOrigin>
Mesh build_triangle_mesh(int nv, int nt, const PointAt& point, const TriangleCorners& tri, const FaceOrigin& origin,
                         const std::string& name, LoadReport& rep, int keep_component_of);

}  // namespace

Mesh mesh_from_soup(const PolygonSoup& soup, const std::string& name, LoadReport* report) {
  LoadReport local;
  LoadReport& rep = report ? *report : local;
  auto fail = [&](const std::string& what) { throw InputError(name + ": " + what); };
  const int nv = static_cast<int>(soup.points.size());
  rep.input_vertices = nv;
  rep.input_faces = static_cast<int>(soup.faces.size());
  if (soup.faces.empty()) fail(nv ? "the file has vertices but no faces" : "the file has no vertices and no faces");
  const PointAt point = [&](int i) { return soup.points[i]; };
  check_points(nv, point, fail);

  // Faces: indices in range, no repeated corner; polygons triangulated in their best-fit plane.
  std::vector<std::array<int, 3>> tris;
  std::vector<int> origin;
  tris.reserve(soup.faces.size());
  origin.reserve(soup.faces.size());
  int degenerate_polygons = 0, first_degenerate_polygon = -1;
  std::vector<Vec3> corners;
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& face = soup.faces[f];
    const auto where = [f] { return "face " + std::to_string(f); };
    if (face.size() < 3) fail(where() + " has only " + std::to_string(face.size()) + " corners (a face needs 3)");
    for (int idx : face)
      if (idx < 0 || idx >= nv)
        fail(where() + " uses vertex index " + std::to_string(idx) + ", out of range (the file has " +
             std::to_string(nv) + " vertices)");
    for (size_t a = 0; a < face.size(); ++a)
      for (size_t b = a + 1; b < face.size(); ++b)
        if (face[a] == face[b]) fail(where() + " repeats vertex " + std::to_string(face[a]));
    if (face.size() == 3) {
      tris.push_back({face[0], face[1], face[2]});
      origin.push_back(static_cast<int>(f));
      continue;
    }
    ++rep.polygons_triangulated;
    corners.clear();
    for (int idx : face) corners.push_back(soup.points[idx]);
    bool degenerate = false;
    for (const auto& t : triangulate_polygon(corners, &degenerate)) {
      tris.push_back({face[t[0]], face[t[1]], face[t[2]]});
      origin.push_back(static_cast<int>(f));
    }
    if (degenerate && degenerate_polygons++ == 0) first_degenerate_polygon = static_cast<int>(f);
  }
  if (degenerate_polygons)
    rep.warnings.push_back(std::to_string(degenerate_polygons) +
                           " polygon faces are self-intersecting or degenerate in their best-fit plane "
                           "(first: face " +
                           std::to_string(first_degenerate_polygon) + "); triangulated anyway");

  rep.face_origin = std::move(origin);
  return build_triangle_mesh(
      nv, static_cast<int>(tris.size()), point, [&tris](int t) { return tris[t]; },
      [&rep](int t) { return rep.face_origin[t]; }, name, rep, -1);
}

Mesh mesh_from_triangles(int n_points, const PointAt& point, int n_triangles, const TriangleAt& triangle,
                         const std::string& name, LoadReport* report, int keep_component_of) {
  LoadReport local;
  LoadReport& rep = report ? *report : local;
  auto fail = [&](const std::string& what) { throw InputError(name + ": " + what); };
  rep.input_vertices = n_points;
  rep.input_faces = n_triangles;
  if (n_triangles <= 0) fail(n_points ? "the mesh has vertices but no faces" : "the mesh has no vertices and no faces");
  check_points(n_points, point, fail);
  // Indices are checked here, then read in place again by each check (no copy of the triangles).
  for (int t = 0; t < n_triangles; ++t) {
    const std::array<int64_t, 3> c = triangle(t);
    for (int k = 0; k < 3; ++k)
      if (c[k] < 0 || c[k] >= n_points)
        fail("face " + std::to_string(t) + " uses vertex index " + std::to_string(c[k]) +
             ", out of range (the mesh has " + std::to_string(n_points) + " vertices)");
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
      fail("face " + std::to_string(t) + " repeats vertex " +
           std::to_string(c[0] == c[1] || c[0] == c[2] ? c[0] : c[1]));
  }
  // The caller's arrays may change under a later read (another thread writing them): every read is
  // range-checked again, so that no index ever leaves the arrays.
  const auto corners = [&](int t) {
    const std::array<int64_t, 3> c = triangle(t);
    for (int k = 0; k < 3; ++k)
      if (c[k] < 0 || c[k] >= n_points)
        fail("the triangles changed while they were read (face " + std::to_string(t) + ")");
    return std::array<int, 3>{static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2])};
  };
  // build_triangle_mesh sets face_origin itself when it builds one component only.
  rep.face_origin.clear();
  rep.vertex_origin.clear();
  Mesh mesh = build_triangle_mesh(
      n_points, n_triangles, point, corners, [](int t) { return t; }, name, rep, keep_component_of);
  if (rep.vertex_origin.empty()) {
    rep.face_origin.resize(n_triangles);
    std::iota(rep.face_origin.begin(), rep.face_origin.end(), 0);
  }
  return mesh;
}

namespace {

// Checks the triangles (duplicates, non-manifold edges and vertices, orientability), re-orients them
// consistently and builds the mesh. The triangles are read through `tri`, never copied: the
// re-orientation is a flag per triangle, applied as the mesh is built. keep_component_of >= 0 (a vertex
// some triangle uses, on input of several components): only that vertex's component is built, and
// rep.vertex_origin / rep.face_origin get the input index of each of its vertices and faces.
template <typename TriangleCorners, typename FaceOrigin>
Mesh build_triangle_mesh(int nv, int nt, const PointAt& point, const TriangleCorners& tri, const FaceOrigin& origin,
                         const std::string& name, LoadReport& rep, int keep_component_of) {
  auto fail = [&](const std::string& what) { throw InputError(name + ": " + what); };
  // Edges: at most two faces each.
  std::vector<EdgeUse> uses = sorted_edge_uses(nv, nt, tri);
  auto edge_name = [](uint64_t key) { return std::to_string(key >> 32) + "-" + std::to_string(key & 0xffffffffu); };
  // Duplicate faces (the same vertex set twice) share all three edges, so they are found on the
  // sorted edge uses: two uses of one edge whose triangles have the same third vertex. Checked over
  // every edge before the non-manifold test, which three copies of a face would also fail.
  const auto third_vertex = [&](const EdgeUse& u) {
    const std::array<int, 3> c = tri(u.tri);
    const int a = static_cast<int>(u.key >> 32), b = static_cast<int>(u.key & 0xffffffffu);
    for (int k = 0; k < 3; ++k)
      if (c[k] != a && c[k] != b) return c[k];
    fail("the triangles changed while they were read (face " + std::to_string(origin(u.tri)) + ")");
    return -1;
  };
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    for (size_t x = i; x < j; ++x)
      for (size_t y = x + 1; y < j; ++y)
        if (third_vertex(uses[x]) == third_vertex(uses[y])) {
          std::array<int, 3> s = tri(uses[x].tri);
          std::sort(s.begin(), s.end());
          fail("faces " + std::to_string(origin(uses[x].tri)) + " and " + std::to_string(origin(uses[y].tri)) +
               " are duplicates (both use vertices " + list_vertices(s) + ")");
        }
    i = j;
  }
  // Interior edges: pairs (first use, second use).
  std::vector<std::pair<const EdgeUse*, const EdgeUse*>> interior;
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i > 2)
      fail("non-manifold edge at vertices " + edge_name(uses[i].key) + " (" + std::to_string(j - i) +
           " faces: " + std::to_string(origin(uses[i].tri)) + ", " + std::to_string(origin(uses[i + 1].tri)) + ", " +
           std::to_string(origin(uses[i + 2].tri)) + (j - i > 3 ? ", ..." : "") + ")");
    if (j - i == 2) interior.push_back({&uses[i], &uses[i + 1]});
    i = j;
  }

  // Vertices: the faces around each must form one fan (no bowtie). Corners c = 3t + k.
  {
    UnionFind fans(3 * nt);
    auto corner = [&](int t, int v) {
      const std::array<int, 3> c = tri(t);
      for (int k = 0; k < 3; ++k)
        if (c[k] == v) return 3 * t + k;
      fail("the triangles changed while they were read (face " + std::to_string(origin(t)) + ")");
      return -1;
    };
    for (const auto& [x, y] : interior) {
      const int a = static_cast<int>(x->key >> 32), b = static_cast<int>(x->key & 0xffffffffu);
      fans.unite(corner(x->tri, a), corner(y->tri, a));
      fans.unite(corner(x->tri, b), corner(y->tri, b));
    }
    std::vector<int> root_of_vertex(nv, -1);
    for (int c = 0; c < 3 * nt; ++c) {
      const int v = tri(c / 3)[c % 3];
      const int r = fans.find(c);
      if (root_of_vertex[v] < 0)
        root_of_vertex[v] = r;
      else if (root_of_vertex[v] != r) {
        // Count the fans for the message.
        std::vector<int> roots;
        for (int c2 = 0; c2 < 3 * nt; ++c2)
          if (tri(c2 / 3)[c2 % 3] == v) roots.push_back(fans.find(c2));
        std::sort(roots.begin(), roots.end());
        const auto n_fans = std::unique(roots.begin(), roots.end()) - roots.begin();
        fail("non-manifold vertex " + std::to_string(v) + " (bowtie: " + std::to_string(n_fans) +
             " separate fans of faces meet only at this vertex)");
      }
    }
  }

  // Orientation: breadth-first over faces; a neighbour across an interior edge must run the edge the
  // other way. A conflict means the surface is not orientable.
  // Per tri t: (neighbour, same direction?) at adjacent[adjacent_start[t] ..], in the order of
  // `interior`.
  std::vector<int> adjacent_start(nt + 1, 0);
  std::vector<std::pair<int, bool>> adjacent(2 * interior.size());
  {
    for (const auto& [x, y] : interior) ++adjacent_start[x->tri + 1], ++adjacent_start[y->tri + 1];
    for (int t = 0; t < nt; ++t) adjacent_start[t + 1] += adjacent_start[t];
    std::vector<int> next(adjacent_start.begin(), adjacent_start.end() - 1);
    for (const auto& [x, y] : interior) {
      const bool same = x->forward == y->forward;
      adjacent[next[x->tri]++] = {y->tri, same};
      adjacent[next[y->tri]++] = {x->tri, same};
    }
  }
  release(interior);
  const auto neighbours = [&](int t) {
    return std::span<const std::pair<int, bool>>(adjacent.data() + adjacent_start[t],
                                                 adjacent.data() + adjacent_start[t + 1]);
  };
  std::vector<int> flip(nt, -1);
  std::vector<int> queue;
  queue.reserve(nt);
  int components = 0;   // each start of the walk below is a new face-connected component
  int kept_start = -1;  // the first triangle of keep_component_of's component, once walked
  for (int start = 0; start < nt; ++start) {
    if (flip[start] >= 0) continue;
    ++components;
    queue.clear();
    flip[start] = 0;
    queue.push_back(start);
    int flipped = 0;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int t = queue[q];
      for (const auto& [s, same] : neighbours(t)) {
        const int want = flip[t] ^ static_cast<int>(same);
        if (flip[s] < 0) {
          flip[s] = want;
          flipped += want;
          queue.push_back(s);
        } else if (flip[s] != want) {
          // Name the shared edge.
          const std::array<int, 3> a = tri(t), b = tri(s);
          int u = -1, w = -1;
          for (int k = 0; k < 3; ++k)
            if (std::find(b.begin(), b.end(), a[k]) != b.end()) (u < 0 ? u : w) = a[k];
          fail("the surface is not orientable (like a Moebius strip): faces " + std::to_string(origin(t)) + " and " +
               std::to_string(origin(s)) + " cannot agree on the direction of edge " + std::to_string(std::min(u, w)) +
               "-" + std::to_string(std::max(u, w)));
        }
      }
    }
    if (keep_component_of >= 0 && kept_start < 0)
      for (int t : queue) {
        const std::array<int, 3> c = tri(t);
        if (c[0] == keep_component_of || c[1] == keep_component_of || c[2] == keep_component_of) kept_start = start;
      }
    // Keep the majority's orientation in this component (ties: the first face's).
    if (2 * flipped > static_cast<int>(queue.size())) {
      for (int t : queue) flip[t] ^= 1;
      flipped = static_cast<int>(queue.size()) - flipped;
    }
    rep.faces_flipped += flipped;
  }
  if (components > 1)
    rep.warnings.push_back(std::to_string(components) +
                           " connected components (later steps use the one that holds the source vertex)");
  if (rep.faces_flipped)
    rep.warnings.push_back("inconsistent face orientation: " + std::to_string(rep.faces_flipped) +
                           " faces re-oriented to agree with their neighbours");
  // Triangle t as it goes into the mesh: re-oriented where its component needed it.
  const auto oriented = [&](int t) {
    std::array<int, 3> c = tri(t);
    if (flip[t]) std::swap(c[1], c[2]);
    return c;
  };

  // Accepted with a warning: zero-area triangles, unreferenced vertices.
  int first_zero = -1;
  for (int t = 0; t < nt; ++t) {
    const std::array<int, 3> c = oriented(t);
    const Vec3 a = point(c[0]);
    const Vec3 e1 = point(c[1]) - a, e2 = point(c[2]) - a;
    const double scale = std::max({e1.sqrnorm(), e2.sqrnorm(), (e2 - e1).sqrnorm()});
    if (OpenMesh::cross(e1, e2).norm() <= 1e-12 * scale) {
      if (rep.zero_area_faces++ == 0) first_zero = t;
    }
  }
  if (rep.zero_area_faces)
    rep.warnings.push_back(std::to_string(rep.zero_area_faces) + " zero-area triangles (first: triangle " +
                           std::to_string(first_zero) + ", from face " + std::to_string(origin(first_zero)) + ")");
  {
    std::vector<char> used(nv, 0);
    for (int t = 0; t < nt; ++t) {
      const std::array<int, 3> c = tri(t);
      used[c[0]] = used[c[1]] = used[c[2]] = 1;
    }
    int first = -1;
    for (int v = 0; v < nv; ++v)
      if (!used[v] && rep.unreferenced_vertices++ == 0) first = v;
    if (rep.unreferenced_vertices)
      rep.warnings.push_back(std::to_string(rep.unreferenced_vertices) +
                             " vertices are used by no face (first: vertex " + std::to_string(first) + ")");
  }

  // Build. Every check OpenMesh's add_face makes has passed, so a failure here is our bug.
  // The triangles as they go into the mesh (read once more), and each corner's edge: the number
  // of its group in the sorted edge uses.
  std::vector<std::array<int, 3>> built(nt);
  for (int t = 0; t < nt; ++t) built[t] = oriented(t);
  std::vector<int> edge_of_corner(3 * static_cast<size_t>(nt), -1);
  int n_edge_ids = 0;
  for (size_t i = 0; i < uses.size(); ++n_edge_ids) {
    size_t j = i;
    for (; j < uses.size() && uses[j].key == uses[i].key; ++j) {
      const std::array<int, 3>& c = built[uses[j].tri];
      int k = 0;
      for (; k < 3; ++k) {
        const uint64_t a = c[k], b = c[(k + 1) % 3];
        if ((std::min(a, b) << 32 | std::max(a, b)) == uses[j].key) break;
      }
      if (k == 3) fail("the triangles changed while they were read (face " + std::to_string(origin(uses[j].tri)) + ")");
      edge_of_corner[3 * static_cast<size_t>(uses[j].tri) + k] = n_edge_ids;
    }
    i = j;
  }
  release(uses);
  release(flip);
  const auto build = [&](Mesh& mesh, const std::vector<std::array<int, 3>>& triangles,
                         const std::vector<int>& corner_edges, const std::vector<int>& input_triangle) {
    const detail::HalfedgeBuildResult r = detail::build_halfedges(mesh, triangles, corner_edges, n_edge_ids);
    if (!r.ok) {
      const int t = input_triangle.empty() ? r.refused_triangle : input_triangle[r.refused_triangle];
      throw AlgorithmError(name + ": could not add validated triangle " + std::to_string(t) + " (" +
                           list_vertices(built[t]) + ") to the mesh");
    }
  };
  Mesh mesh;
  if ((components > 1 || rep.unreferenced_vertices > 0) && kept_start >= 0) {
    // One component (without unused vertices): its triangles are those the walk from kept_start
    // reaches again.
    std::vector<char> in_component(nt, 0);
    queue.assign(1, kept_start);
    in_component[kept_start] = 1;
    for (size_t q = 0; q < queue.size(); ++q)
      for (const auto& [s, same] : neighbours(queue[q]))
        if (!in_component[s]) in_component[s] = 1, queue.push_back(s);
    std::vector<int> new_index(nv, -1);
    for (int t = 0; t < nt; ++t)
      if (in_component[t])
        for (int v : tri(t)) new_index[v] = 0;
    rep.vertex_origin.clear();
    for (int v = 0; v < nv; ++v)
      if (new_index[v] == 0) new_index[v] = static_cast<int>(rep.vertex_origin.size()), rep.vertex_origin.push_back(v);
    rep.face_origin.clear();
    rep.face_origin.reserve(queue.size());
    mesh.reserve(rep.vertex_origin.size(), queue.size() * 3 / 2 + 3, queue.size());
    for (int v : rep.vertex_origin) mesh.add_vertex(point(v));
    std::vector<std::array<int, 3>> triangles;
    std::vector<int> corner_edges, input_triangle;
    triangles.reserve(queue.size());
    corner_edges.reserve(3 * queue.size());
    input_triangle.reserve(queue.size());
    for (int t = 0; t < nt; ++t) {
      if (!in_component[t]) continue;
      std::array<int, 3> c = built[t];
      for (int k = 0; k < 3; ++k) {
        if (new_index[c[k]] < 0)
          fail("the triangles changed while they were read (face " + std::to_string(origin(t)) + ")");
        c[k] = new_index[c[k]];
        corner_edges.push_back(edge_of_corner[3 * static_cast<size_t>(t) + k]);
      }
      triangles.push_back(c);
      input_triangle.push_back(t);
      rep.face_origin.push_back(origin(t));
    }
    build(mesh, triangles, corner_edges, input_triangle);
    return mesh;
  }
  release(adjacent);
  release(adjacent_start);
  release(queue);
  mesh.reserve(nv, static_cast<size_t>(nt) * 3 / 2 + 3, nt);
  for (int i = 0; i < nv; ++i) mesh.add_vertex(point(i));
  build(mesh, built, edge_of_corner, {});
  return mesh;
}

}  // namespace
}  // namespace hcut
