// Small disk meshes for the param tests and benchmark, built from scratch (no cut module needed).
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace hcut::test {

struct TestDisk {
  Mesh mesh;
  std::vector<int> input_vertex;   // identity unless a test permutes it
  std::vector<int> boundary_loop;  // in boundary-halfedge "next" order
};

// The one boundary loop, walking the boundary halfedges (their next order).
inline std::vector<int> boundary_loop_of(const Mesh& m) {
  for (auto h : m.halfedges()) {
    if (!m.is_boundary(h)) continue;
    std::vector<int> loop;
    auto g = h;
    do {
      loop.push_back(m.from_vertex_handle(g).idx());
      g = m.next_halfedge_handle(g);
      if (loop.size() > m.n_vertices()) throw std::runtime_error("boundary walk does not close");
    } while (g != h);
    return loop;
  }
  return {};
}

inline TestDisk make_disk(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& faces) {
  TestDisk d;
  for (const Vec3& p : points) d.mesh.add_vertex(p);
  for (const auto& f : faces) {
    const auto fh = d.mesh.add_face(d.mesh.vertex_handle(f[0]), d.mesh.vertex_handle(f[1]), d.mesh.vertex_handle(f[2]));
    if (!fh.is_valid()) throw std::runtime_error("make_disk: face rejected");
  }
  d.input_vertex.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) d.input_vertex[i] = static_cast<int>(i);
  d.boundary_loop = boundary_loop_of(d.mesh);
  return d;
}

// (nx+1) x (ny+1) grid over [0,w] x [0,h], z = height(x, y), diagonals alternating per cell;
// faces counter-clockwise seen from +z.
template <class Height>
TestDisk make_grid(int nx, int ny, double w, double h, Height height) {
  std::vector<Vec3> pts;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = w * i / nx, y = h * j / ny;
      pts.emplace_back(x, y, height(x, y));
    }
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  std::vector<std::array<int, 3>> faces;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        faces.push_back({a, b, c});
        faces.push_back({a, c, d});
      } else {
        faces.push_back({a, b, d});
        faces.push_back({b, c, d});
      }
    }
  return make_disk(pts, faces);
}

inline TestDisk make_bumpy_grid(int n) {
  return make_grid(n, n, 1.0, 1.0, [](double x, double y) {
    return 0.15 * std::sin(3 * std::numbers::pi * x) * std::cos(2 * std::numbers::pi * y) +
           0.1 * std::exp(-20 * ((x - 0.3) * (x - 0.3) + (y - 0.6) * (y - 0.6)));
  });
}

// Unit hemisphere z >= 0: a pole and `rings` latitude rings of `segments` vertices down to the
// equator (the boundary). Faces oriented outward (counter-clockwise seen from outside).
inline TestDisk make_hemisphere(int rings, int segments) {
  std::vector<Vec3> pts{Vec3(0, 0, 1)};
  for (int r = 1; r <= rings; ++r) {
    const double polar = 0.5 * std::numbers::pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double az = 2 * std::numbers::pi * (s + 0.5 * (r % 2)) / segments;
      pts.emplace_back(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az), std::cos(polar));
    }
  }
  auto id = [segments](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  std::vector<std::array<int, 3>> faces;
  for (int s = 0; s < segments; ++s) faces.push_back({0, id(1, s), id(1, s + 1)});
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      // ring r+1 is offset by half a step relative to ring r (alternating)
      if (r % 2 == 1) {
        faces.push_back({id(r, s), id(r + 1, s), id(r + 1, s + 1)});
        faces.push_back({id(r, s), id(r + 1, s + 1), id(r, s + 1)});
      } else {
        faces.push_back({id(r, s), id(r + 1, s), id(r, s + 1)});
        faces.push_back({id(r, s + 1), id(r + 1, s), id(r + 1, s + 1)});
      }
    }
  return make_disk(pts, faces);
}

// A bumpy grid in which some triangles have zero 3D area: in cells along a middle row, the
// lower-right vertex b of triangle (a, b, c) is moved onto the midpoint of a and c (collinear), and
// one vertex is moved onto its neighbour (a zero-length edge, coincident points).
inline TestDisk make_degenerate_grid(int n) {
  TestDisk d = make_bumpy_grid(n);
  Mesh& m = d.mesh;
  auto vh = [&](int i, int j) { return m.vertex_handle(j * (n + 1) + i); };
  const int j = n / 2;
  for (int i = (j % 2 == 0 ? 1 : 0) + 1; i + 1 < n; i += 4) {
    if ((i + j) % 2 != 0) continue;  // the (a, b, c) split
    m.set_point(vh(i + 1, j), (m.point(vh(i, j)) + m.point(vh(i + 1, j + 1))) / 2);
  }
  m.set_point(vh(2, 2), m.point(vh(3, 2)));
  return d;
}

}  // namespace hcut::test
