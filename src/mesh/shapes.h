// Simple parametric shapes with known geometry, for known-answer tests (geodesic distances, cuts).
// Each builds a polygon soup and goes through mesh_from_soup, so every shape is a validated manifold
// triangle mesh. All are oriented with outward normals (the grid's point to +z). Vertex layouts are
// part of the interface: tests pick sources by these formulas.
#pragma once

#include <cstdint>

#include "mesh/mesh.h"

namespace hcut {

// Flat rectangle in the plane z = 0, nx x ny cells, two triangles per cell.
// Vertex (i, j), 0 <= i <= nx, 0 <= j <= ny: index j*(nx+1) + i, at (i*width/nx + shear*y, y, 0)
// with y = j*height/ny. Vertex 0 is the corner (0,0,0). One boundary loop; genus 0.
// Diagonals: cell (i, j) is split along (i,j)-(i+1,j+1), or, with alternate_diagonals, along
// (i+1,j)-(i,j+1) when i+j is odd. shear > 0 makes the triangles obtuse (the angle at (i+1, j) of
// triangle (i,j),(i+1,j),(i+1,j+1) is above 90 degrees).
struct GridOptions {
  int nx = 10, ny = 10;
  double width = 1.0, height = 1.0;
  double shear = 0.0;
  bool alternate_diagonals = false;
};
Mesh make_grid(const GridOptions& options = {});

// Open cylinder around the z axis (two boundary loops, the ends), n segments around, m along.
// Vertex (i, j), 0 <= i < n, 0 <= j <= m: index j*n + i, at (radius*cos(2 pi i/n),
// radius*sin(2 pi i/n), height*j/m). Vertex 0 is (radius, 0, 0).
struct CylinderOptions {
  int n = 32, m = 8;
  double radius = 1.0, height = 2.0;
};
Mesh make_cylinder(const CylinderOptions& options = {});

// Open cone (one boundary loop, the base at z = 0), apex vertex 0 at (0, 0, height).
// Ring j = 1..m, i = 0..n-1: index 1 + (j-1)*n + i, at radius radius*j/m, angle 2 pi i/n,
// z = height*(1 - j/m). The base ring is j = m. The total angle at the apex is
// 2 pi * radius / sqrt(radius^2 + height^2) (as n grows).
struct ConeOptions {
  int n = 32, m = 8;
  double radius = 1.0, height = 1.0;
};
Mesh make_cone(const ConeOptions& options = {});

// Closed cube [-size/2, size/2]^3, each face an k x k grid of cells (two triangles each).
// Vertices: the points (i, j, l) of the (k+1)^3 lattice that lie on the surface, in lexicographic
// order with i fastest, then j, then l; position ((i/k - 1/2) size, (j/k - 1/2) size, (l/k - 1/2) size).
// Vertex 0 is the corner (-,-,-), the last vertex is (+,+,+). cube_vertex() gives the index.
struct CubeOptions {
  int k = 4;
  double size = 1.0;
};
Mesh make_cube(const CubeOptions& options = {});
// Index of lattice point (i, j, l) in make_cube's vertex order; -1 when it is not on the surface.
int cube_vertex(int k, int i, int j, int l);

// Closed torus around the z axis: n samples around the axis (angle theta), m around the tube (phi).
// Vertex (i, j), 0 <= i < n, 0 <= j < m: index i*m + j, at ((R + r cos phi) cos theta,
// (R + r cos phi) sin theta, r sin phi) with theta = 2 pi i/n, phi = 2 pi j/m. Vertex 0 is
// (R + r, 0, 0) on the outer equator; vertex m/2 (m even) is (R - r, 0, 0) on the inner one.
struct TorusOptions {
  int n = 48, m = 24;
  double R = 1.0, r = 0.4;
};
Mesh make_torus(const TorusOptions& options = {});

// A torus with sliver triangles: the tube is sampled m times and the axis direction stretch*m times
// (so triangles are long and thin), then random edges are flipped (seeded, deterministic): attempts =
// flip_fraction * edges. A flip is made only when it is legal (interior edge, the new edge does not
// exist yet, both end vertices keep valence >= 3) and both new triangles keep a positive area and
// face the same way as the old ones (no folds). Vertex layout as make_torus with n = stretch*m.
struct SliverTorusOptions {
  int m = 6;
  int stretch = 50;
  double R = 1.0, r = 0.4;
  double flip_fraction = 0.3;
  uint64_t seed = 1;
};
Mesh make_sliver_torus(const SliverTorusOptions& options = {});

}  // namespace hcut
