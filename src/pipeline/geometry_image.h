// Geometry images (X. Gu, S. J. Gortler, H. Hoppe, "Geometry Images", SIGGRAPH 2002): the square
// parameterization of a cut disk resampled on a regular N x N grid, and the grid as a remesh of
// the surface with its boundary stitched as the cut prescribes.
//
// Sample (i, j), 0 <= i, j < N, is the surface point at UV (i / (N - 1), j / (N - 1)).
// - Interior samples: the disk face whose UV triangle holds the point (a bucket grid over the UV
//   triangles; on a tie the face where the point is deepest inside), 3D by barycentric
//   interpolation. A point no triangle holds (only possible where the map's boundary lies inside
//   the square) takes the nearest triangle's closest point.
// - Boundary samples lie on the disk's boundary loop, i.e. on the cut: sample s of side k (from
//   corner k) is the point of the loop between corner k and corner k + 1 whose coordinate along
//   the side is s / (N - 1). Along a side, the boundary vertices' coordinates increase (the arc
//   boundary lifts runs perpendicular to the side, the optimized one keeps the order), so the
//   point is unique. The corners are cut vertices.
// Stitching: a point on the cut is a mesh vertex or a point (edge, t) of a cut edge. Each cut edge
// appears twice on the loop, once per side of the cut; every boundary sample is inserted at its
// place on the other side too (into the boundary grid edge that spans it), and so is every cut
// vertex. The grid triangles along the boundary are split by those points (a fan from their
// third corner), and the boundary points are welded by what point of the cut they are. The result
// is one closed surface of the input's genus (for a closed input; input boundary edges, on the
// loop once, stay boundary). A corner cell is one fan from its interior grid vertex over its two
// boundary edges; where the cut folds back round a branch tip (augmented cuts), the fold is
// dropped from the fan.
//
// Preconditions: disk = cut_open(mesh, cut) (disk.input_vertex indexes `mesh`); square is a
// parameterization of disk onto the square (4 corners, no flips); 65 <= size <= 1025, size - 1 a
// power of two. Throws std::invalid_argument for a bad size or a map that is not a square,
// AlgorithmError when the stitched remesh is not a manifold surface.
#pragma once

#include <array>
#include <vector>

#include "cut/disk_mesh.h"
#include "mesh/mesh.h"
#include "param/param_result.h"

namespace hcut {

struct GeometryImageOptions {
  int size = 257;  // N: 2^k + 1, 65..1025
};

struct GeometryImage {
  int size = 0;
  std::vector<Vec3> position;               // N * N samples, row-major by j (v) then i (u): position[j * N + i]
  Vec3 box_min{0, 0, 0}, box_max{0, 0, 0};  // bounding box of the samples
  Mesh remesh;                              // the stitched grid (vertices: interior samples, then cut points)
  int stitched_points = 0;                  // points of the cut in the remesh (welded boundary samples)
  int snapped_samples = 0;        // interior samples outside every UV triangle (taken from the nearest)
  std::vector<int> sample_face;  // N * N: the disk face an interior sample is in (-1 on the boundary)
  std::vector<int> face_sample;  // per remesh face: an interior sample (j * N + i) of its grid cell
};

// True for 65, 129, 257, 513, 1025.
bool valid_geometry_image_size(int size);

GeometryImage make_geometry_image(const Mesh& mesh, const DiskMesh& disk, const ParamResult& square,
                                  const GeometryImageOptions& options = {});

}  // namespace hcut
