// A quasi-Newton descent of the mesh L2 stretch over every free UV coordinate at once.
//
// The normalized mesh L2 stretch of Sander et al. 2001 (stretch.h) squared is proportional to
// E * S, E = sum over faces of L2(T)^2 A3D(T) and S = sum of A2D(T). This minimizes E * S over the
// coordinates each vertex is free in (VertexFreedom) with L-BFGS (J. Nocedal, "Updating
// quasi-Newton matrices with limited storage", Math. Comp. 35, 1980; D. Liu, J. Nocedal, Math.
// Programming 45, 1989), its gradient in closed form. Every step is backtracked (Armijo) until it
// lowers E * S, which is +inf on a map with a flipped face, so the map never flips, and boundary
// vertices, which slide along straight sides or round the circle, keep their order along the
// boundary (passing a neighbour would flip the face on their common boundary edge).
//
// The vertex-by-vertex moves of sliding_boundary.cpp converge slowly where the error is smooth
// over many vertices; this moves all of them together, and those moves then finish what is left.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/progress.h"

namespace hcut::detail {

enum class VertexFreedom : uint8_t {
  Fixed,     // does not move
  Free,      // both coordinates (interior vertices)
  AlongU,    // u only (the square's bottom and top sides)
  AlongV,    // v only (the square's left and right sides)
  OnCircle,  // round the unit circle (its angle)
};

struct StretchDescentOptions {
  int max_iterations = 400;  // L-BFGS iterations at most
  // Stop when E * S fell by less than this (relative) over the last `window` iterations.
  double tolerance = 1e-5;
  int window = 10;
  int history = 8;  // L-BFGS correction pairs kept
};

struct StretchDescentResult {
  int iterations = 0;    // iterations that moved the map
  double l2_before = 0;  // normalized mesh L2 at the start and at the end
  double l2_after = 0;
};

// Lowers the normalized mesh L2 stretch of `uv` (a map of `disk` without flipped faces) by moving
// the free coordinates of `freedom` (one entry per disk vertex). uv stays flip-free and its L2
// never rises. Throws std::invalid_argument when the sizes do not match or uv has a flipped face;
// hcut::Cancelled through `progress`.
StretchDescentResult descend_stretch(const Mesh& disk, const std::vector<VertexFreedom>& freedom, std::vector<Vec2>& uv,
                                     const StretchDescentOptions& options = {}, const Progress& progress = {});

}  // namespace hcut::detail
