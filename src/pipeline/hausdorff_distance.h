// Two-sided Hausdorff distance between two triangle meshes, estimated on samples: every vertex,
// edge midpoint and face centroid of each mesh, against the other mesh's surface (exact closest
// points on its triangles, found through a uniform grid of triangle bounding boxes; a sample's
// search stops at the first triangle nearer than the largest distance so far, which cannot
// change the maximum). It is a lower
// bound of the true distance that converges with the meshes' resolution; for a remesh whose
// vertices lie on the input, the samples on the remesh's faces are where it departs from it.
//
// Preconditions: triangle meshes with at least one face each (std::invalid_argument otherwise).
#pragma once

#include "mesh/mesh.h"

namespace hcut {

struct HausdorffOptions {
  bool edge_midpoints = true;  // sample edge midpoints as well as vertices and face centroids
};

struct HausdorffResult {
  double a_to_b = 0;  // largest distance from a sample of a to the surface of b
  double b_to_a = 0;
  Vec3 a_to_b_at{0, 0, 0};  // the sample of a where a_to_b is reached
  Vec3 b_to_a_at{0, 0, 0};
  int a_to_b_face = -1;  // a face of a that sample is on (-1: none, all distances 0)
  int b_to_a_face = -1;
  double distance = 0;  // max of the two
  double diagonal = 0;  // bounding-box diagonal of b (the reference)
};

HausdorffResult hausdorff_distance(const Mesh& a, const Mesh& b, const HausdorffOptions& options = {});

}  // namespace hcut
