// The result of parameterizing a disk mesh, and its stretch (Sander et al. 2001, NOTES.md §1).
#pragma once

#include <vector>

#include "mesh/mesh.h"

namespace hcut {

enum class BoundaryShape { Square, Circle };
// Arc: the boundary fixed by arc length (boundary_map.h, the paper's setting); Optimized: the
// boundary vertices slide along the domain's boundary with the interior (sliding_boundary.h).
enum class BoundaryPlacement { Arc, Optimized };

struct StretchMetrics {
  double l2 = 0;                  // normalized L2 stretch of the whole mesh (1.0 = isometry); +inf with flips
  double linf = 0;                // normalized L-infinity stretch; +inf with flips
  int flipped = 0;                // triangles with parametric signed area <= 0
  std::vector<double> face_l2;    // per face normalized L2(T) (for colouring)
  std::vector<double> face_linf;  // per face normalized Linf(T)
};

struct ParamResult {
  BoundaryShape shape = BoundaryShape::Square;
  std::vector<Vec2> uv;  // per disk vertex
  StretchMetrics stretch;
  int iterations = 0;               // stretch-minimizing iterations run (0 = mean-value only)
  std::vector<double> l2_history;   // mesh L2 after the mean-value solve and each iteration
  int best_iteration = 0;           // index in l2_history of the map kept in uv (0 = mean-value)
  int solver_iterations = 0;        // iterative backends: iterations of the stretch-minimizing map's linear solves
  std::vector<int> corners;         // square: disk vertices at (0,0), (1,0), (1,1), (0,1); circle: empty
  int bulged_chords = 0;            // square: dividing edges whose boundary arc was lifted (boundary_map.h)
  bool boundary_optimized = false;  // the boundary slid with the interior (sliding_boundary.h)
  int descent_iterations = 0;       // optimized boundary: iterations of its L-BFGS stretch descent
  int polish_sweeps = 0;            // optimized boundary: sweeps of its vertex-by-vertex descent kept
};

}  // namespace hcut
