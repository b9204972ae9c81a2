// Small meshes with known geodesic distances, built inside the geodesic tests.
#pragma once

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace hcut::test {

inline Mesh::VertexHandle add_v(Mesh& m, double x, double y, double z) { return m.add_vertex(Vec3(x, y, z)); }

// (nx+1) x (ny+1) vertices on [0, w] x [0, h] in the plane z = 0, vertex (i, j) = j * (nx+1) + i.
// Each cell split along a diagonal; `alternate` alternates the diagonal (a "criss-cross" grid).
// `shear` moves row j by shear * j in x (sheared rows make obtuse triangles).
inline Mesh make_grid(int nx, int ny, double w, double h, bool alternate = false, double shear = 0) {
  Mesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) add_v(m, w * i / nx + shear * j, h * j / ny, 0);
  auto vh = [&](int i, int j) { return m.vertex_handle(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const bool d = alternate ? ((i + j) % 2 == 0) : true;
      if (d) {
        m.add_face(vh(i, j), vh(i + 1, j), vh(i + 1, j + 1));
        m.add_face(vh(i, j), vh(i + 1, j + 1), vh(i, j + 1));
      } else {
        m.add_face(vh(i, j), vh(i + 1, j), vh(i, j + 1));
        m.add_face(vh(i + 1, j), vh(i + 1, j + 1), vh(i, j + 1));
      }
    }
  return m;
}

// Open cylinder of radius r, height h: n around, k rings (vertex (i, j) = j * n + i at angle 2πi/n).
inline Mesh make_cylinder(int n, int k, double r, double h) {
  Mesh m;
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      add_v(m, r * std::cos(a), r * std::sin(a), h * j / k);
    }
  auto vh = [&](int i, int j) { return m.vertex_handle(j * n + (i % n)); };
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face(vh(i, j), vh(i + 1, j), vh(i + 1, j + 1));
      m.add_face(vh(i, j), vh(i + 1, j + 1), vh(i, j + 1));
    }
  return m;
}

// Open cone: apex (vertex 0) at height h above a base circle of radius r; n around, k rings, the
// ring j at slant distance j/k * slant from the apex. Vertex (i, j>0) = 1 + (j-1) * n + i.
inline Mesh make_cone(int n, int k, double r, double h) {
  Mesh m;
  add_v(m, 0, 0, h);
  for (int j = 1; j <= k; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, t = double(j) / k;
      add_v(m, t * r * std::cos(a), t * r * std::sin(a), h * (1 - t));
    }
  auto vh = [&](int i, int j) { return m.vertex_handle(j == 0 ? 0 : 1 + (j - 1) * n + (i % n)); };
  for (int i = 0; i < n; ++i) m.add_face(vh(0, 0), vh(i, 1), vh(i + 1, 1));
  for (int j = 1; j < k; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face(vh(i, j), vh(i, j + 1), vh(i + 1, j + 1));
      m.add_face(vh(i, j), vh(i + 1, j + 1), vh(i + 1, j));
    }
  return m;
}

// Closed cube [0, s]^3, each face an n x n grid of squares split in two triangles (shared vertices).
inline Mesh make_cube(int n, double s) {
  Mesh m;
  std::vector<std::vector<std::vector<int>>> id(n + 1, std::vector<std::vector<int>>(n + 1, std::vector<int>(n + 1, -1)));
  auto vid = [&](int i, int j, int k) {
    int& r = id[i][j][k];
    if (r < 0) r = add_v(m, s * i / n, s * j / n, s * k / n).idx();
    return m.vertex_handle(r);
  };
  // For each of the 6 faces: a map (u, v) -> (i, j, k), oriented outwards.
  auto quad = [&](auto map) {
    for (int u = 0; u < n; ++u)
      for (int v = 0; v < n; ++v) {
        auto a = map(u, v), b = map(u + 1, v), c = map(u + 1, v + 1), d = map(u, v + 1);
        m.add_face(vid(a[0], a[1], a[2]), vid(b[0], b[1], b[2]), vid(c[0], c[1], c[2]));
        m.add_face(vid(a[0], a[1], a[2]), vid(c[0], c[1], c[2]), vid(d[0], d[1], d[2]));
      }
  };
  using A = std::array<int, 3>;
  quad([&](int u, int v) { return A{v, u, 0}; });      // z = 0, normal -z
  quad([&](int u, int v) { return A{u, v, n}; });      // z = s, +z
  quad([&](int u, int v) { return A{u, 0, v}; });      // y = 0, -y
  quad([&](int u, int v) { return A{v, n, u}; });      // y = s, +y
  quad([&](int u, int v) { return A{0, v, u}; });      // x = 0, -x
  quad([&](int u, int v) { return A{n, u, v}; });      // x = s, +x
  return m;
}

// Torus: n around the big circle (radius R), k around the tube (radius r).
inline Mesh make_torus(int n, int k, double R, double r) {
  Mesh m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / k;
      add_v(m, (R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
    }
  auto vh = [&](int i, int j) { return m.vertex_handle((i % n) * k + (j % k)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) {
      m.add_face(vh(i, j), vh(i + 1, j), vh(i + 1, j + 1));
      m.add_face(vh(i, j), vh(i + 1, j + 1), vh(i, j + 1));
    }
  return m;
}

// A torus sampled `ratio` times finer around the tube than around the big circle, then about a
// third of its edges flipped at random (where the flip is legal): a mesh full of slivers.
inline Mesh make_sliver_torus(int n, int ratio, unsigned seed) {
  Mesh m = make_torus(n, n * ratio, 1.0, 0.4);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (const auto e : m.edges())
    if (u(rng) < 0.33 && m.is_flip_ok(e)) m.flip(e);
  return m;
}

inline bool read_model(const std::string& path, Mesh& m) {
  m.clear();
  return OpenMesh::IO::read_mesh(m, path);
}

}  // namespace hcut::test
