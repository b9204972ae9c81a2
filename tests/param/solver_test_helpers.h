// Helpers shared by the linear-solver tests: comparing two maps, choosing a backend.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "param/fixed_boundary_solver.h"

namespace hcut::test {

// Largest distance between corresponding UVs; infinity when the maps differ in size.
inline double max_uv_difference(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return INFINITY;
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).norm());
  return m;
}

inline FixedBoundarySolverOptions backend_options(LinearBackend backend) {
  FixedBoundarySolverOptions o;
  o.backend = backend;
  return o;
}

}  // namespace hcut::test
