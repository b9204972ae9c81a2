#include "param/mean_value_parameterization.h"

#include "param/fixed_boundary_solver.h"
#include "param/mean_value_weights.h"
#include "param/stretch.h"

namespace hcut {

ParamResult parameterize_mean_value(const Mesh& disk, const std::vector<int>& boundary_loop,
                                    const std::vector<int>& input_vertex, const BoundaryMapOptions& boundary) {
  const BoundaryMap map = map_boundary(disk, boundary_loop, input_vertex, boundary);
  FixedBoundarySolver solver(disk, map.loop, map.position);
  ParamResult r;
  r.shape = boundary.shape;
  r.uv = solver.solve(mean_value_weights(disk));
  r.stretch = compute_stretch(disk, r.uv);
  r.l2_history.push_back(r.stretch.l2);
  r.corners = map.corners;
  r.bulged_chords = map.bulged_chords;
  return r;
}

}  // namespace hcut
