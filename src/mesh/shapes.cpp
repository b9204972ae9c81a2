#include "mesh/shapes.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "mesh/polygon_soup.h"

namespace hcut {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// Our shapes are built consistently oriented and clean: any warning is a bug in this file.
Mesh build(const PolygonSoup& soup, const std::string& name) {
  LoadReport report;
  Mesh mesh = mesh_from_soup(soup, name, &report);
  if (!report.warnings.empty()) throw std::logic_error(name + ": " + report.warnings.front());
  return mesh;
}

// Two triangles of the quad a-b-c-d (counter-clockwise), split along a-c (or b-d).
void add_quad(PolygonSoup& soup, int a, int b, int c, int d, bool along_bd = false) {
  if (!along_bd) {
    soup.faces.push_back({a, b, c});
    soup.faces.push_back({a, c, d});
  } else {
    soup.faces.push_back({a, b, d});
    soup.faces.push_back({b, c, d});
  }
}

}  // namespace

Mesh make_grid(const GridOptions& o) {
  require(o.nx >= 1 && o.ny >= 1, "make_grid: nx and ny must be at least 1");
  require(o.width > 0 && o.height > 0, "make_grid: width and height must be positive");
  PolygonSoup soup;
  for (int j = 0; j <= o.ny; ++j)
    for (int i = 0; i <= o.nx; ++i) {
      const double y = o.height * j / o.ny;
      soup.points.emplace_back(o.width * i / o.nx + o.shear * y, y, 0.0);
    }
  auto id = [&](int i, int j) { return j * (o.nx + 1) + i; };
  for (int j = 0; j < o.ny; ++j)
    for (int i = 0; i < o.nx; ++i)
      add_quad(soup, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1), o.alternate_diagonals && (i + j) % 2);
  return build(soup, "grid");
}

Mesh make_cylinder(const CylinderOptions& o) {
  require(o.n >= 3 && o.m >= 1, "make_cylinder: needs n >= 3 and m >= 1");
  PolygonSoup soup;
  for (int j = 0; j <= o.m; ++j)
    for (int i = 0; i < o.n; ++i) {
      const double t = 2 * std::numbers::pi * i / o.n;
      soup.points.emplace_back(o.radius * std::cos(t), o.radius * std::sin(t), o.height * j / o.m);
    }
  auto id = [&](int i, int j) { return j * o.n + (i % o.n); };
  for (int j = 0; j < o.m; ++j)
    for (int i = 0; i < o.n; ++i) add_quad(soup, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return build(soup, "cylinder");
}

Mesh make_cone(const ConeOptions& o) {
  require(o.n >= 3 && o.m >= 1, "make_cone: needs n >= 3 and m >= 1");
  PolygonSoup soup;
  soup.points.emplace_back(0.0, 0.0, o.height);
  for (int j = 1; j <= o.m; ++j)
    for (int i = 0; i < o.n; ++i) {
      const double t = 2 * std::numbers::pi * i / o.n, rho = o.radius * j / o.m;
      soup.points.emplace_back(rho * std::cos(t), rho * std::sin(t), o.height * (1.0 - double(j) / o.m));
    }
  auto id = [&](int i, int j) { return 1 + (j - 1) * o.n + (i % o.n); };
  // Outward normals: going down the cone (j up) and counter-clockwise around z.
  for (int i = 0; i < o.n; ++i) soup.faces.push_back({0, id(i, 1), id(i + 1, 1)});
  for (int j = 1; j < o.m; ++j)
    for (int i = 0; i < o.n; ++i) add_quad(soup, id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j));
  return build(soup, "cone");
}

int cube_vertex(int k, int i, int j, int l) {
  if (i < 0 || j < 0 || l < 0 || i > k || j > k || l > k) return -1;
  auto on_surface = [k](int a, int b, int c) { return a == 0 || b == 0 || c == 0 || a == k || b == k || c == k; };
  if (!on_surface(i, j, l)) return -1;
  // Count surface points before (i, j, l) in lexicographic order (l slowest, i fastest).
  const int layer = (k + 1) * (k + 1);  // a full l-layer (l = 0 or l = k)
  const int ring = 4 * k;               // an inner l-layer: only its border
  int index = 0;
  if (l > 0) index += layer + (l - 1) * ring;
  if (l == k && l > 0) index = layer + (k - 1) * ring;
  if (l == 0 || l == k) return index + j * (k + 1) + i;
  // Inner layer: row j = 0 and j = k are full (k+1 points), inner rows have 2 points (i = 0, i = k).
  if (j == 0) return index + i;
  index += k + 1;
  if (j < k) return index + (j - 1) * 2 + (i == 0 ? 0 : 1);
  return index + (k - 1) * 2 + i;
}

Mesh make_cube(const CubeOptions& o) {
  require(o.k >= 1, "make_cube: needs k >= 1");
  const int k = o.k;
  PolygonSoup soup;
  for (int l = 0; l <= k; ++l)
    for (int j = 0; j <= k; ++j)
      for (int i = 0; i <= k; ++i)
        if (cube_vertex(k, i, j, l) >= 0)
          soup.points.emplace_back((double(i) / k - 0.5) * o.size, (double(j) / k - 0.5) * o.size,
                                   (double(l) / k - 0.5) * o.size);
  // Each face of the cube: a lattice map (a, b) -> (i, j, l), oriented so that the a- and b-directions
  // and the outward normal form a right-handed frame.
  auto face = [&](auto point) {
    for (int b = 0; b < k; ++b)
      for (int a = 0; a < k; ++a) add_quad(soup, point(a, b), point(a + 1, b), point(a + 1, b + 1), point(a, b + 1));
  };
  face([&](int a, int b) { return cube_vertex(k, b, a, 0); });  // z = min, normal -z: (y, x)
  face([&](int a, int b) { return cube_vertex(k, a, b, k); });  // z = max, normal +z: (x, y)
  face([&](int a, int b) { return cube_vertex(k, a, 0, b); });  // y = min, normal -y: (x, z)
  face([&](int a, int b) { return cube_vertex(k, b, k, a); });  // y = max, normal +y: (z, x)
  face([&](int a, int b) { return cube_vertex(k, 0, b, a); });  // x = min, normal -x: (z, y)
  face([&](int a, int b) { return cube_vertex(k, k, a, b); });  // x = max, normal +x: (y, z)
  return build(soup, "cube");
}

namespace {

PolygonSoup torus_soup(int n, int m, double R, double r) {
  PolygonSoup soup;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double t = 2 * std::numbers::pi * i / n, p = 2 * std::numbers::pi * j / m;
      soup.points.emplace_back((R + r * std::cos(p)) * std::cos(t), (R + r * std::cos(p)) * std::sin(t),
                               r * std::sin(p));
    }
  auto id = [&](int i, int j) { return (i % n) * m + (j % m); };
  // (theta, phi) with the outward normal is right-handed.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) add_quad(soup, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return soup;
}

}  // namespace

Mesh make_torus(const TorusOptions& o) {
  require(o.n >= 3 && o.m >= 3, "make_torus: needs n >= 3 and m >= 3");
  require(o.R > o.r && o.r > 0, "make_torus: needs R > r > 0");
  return build(torus_soup(o.n, o.m, o.R, o.r), "torus");
}

Mesh make_sliver_torus(const SliverTorusOptions& o) {
  require(o.m >= 3 && o.stretch >= 1, "make_sliver_torus: needs m >= 3 and stretch >= 1");
  require(o.R > o.r && o.r > 0, "make_sliver_torus: needs R > r > 0");
  Mesh mesh = build(torus_soup(o.stretch * o.m, o.m, o.R, o.r), "sliver torus");
  std::mt19937_64 rng(o.seed);  // the engine's output sequence is fixed by the standard
  const uint64_t n_edges = mesh.n_edges();
  const uint64_t attempts = static_cast<uint64_t>(o.flip_fraction * static_cast<double>(n_edges));
  for (uint64_t a = 0; a < attempts; ++a) {
    const auto e = Mesh::EdgeHandle(static_cast<int>(rng() % n_edges));
    if (!mesh.is_flip_ok(e)) continue;
    const auto h = mesh.halfedge_handle(e, 0), g = mesh.halfedge_handle(e, 1);
    const auto v0 = mesh.to_vertex_handle(h), v1 = mesh.to_vertex_handle(g);
    if (mesh.valence(v0) <= 3 || mesh.valence(v1) <= 3) continue;
    const auto a0 = mesh.to_vertex_handle(mesh.next_halfedge_handle(h));  // opposite in h's face
    const auto a1 = mesh.to_vertex_handle(mesh.next_halfedge_handle(g));
    const Vec3 p0 = mesh.point(v0), p1 = mesh.point(v1), q0 = mesh.point(a0), q1 = mesh.point(a1);
    // h runs v1 -> v0: old faces (v1, v0, a0) and (v0, v1, a1); new ones (a0, v1, a1) and (v0, a0, a1).
    const Vec3 n_old = OpenMesh::cross(p0 - p1, q0 - p1) + OpenMesh::cross(p1 - p0, q1 - p0);
    const Vec3 n_a = OpenMesh::cross(p1 - q0, q1 - q0);
    const Vec3 n_b = OpenMesh::cross(q0 - p0, q1 - p0);
    const double scale = (q1 - q0).sqrnorm() * n_old.norm();
    if (OpenMesh::dot(n_a, n_old) <= 1e-9 * scale || OpenMesh::dot(n_b, n_old) <= 1e-9 * scale) continue;
    mesh.flip(e);
  }
  return mesh;
}

}  // namespace hcut
