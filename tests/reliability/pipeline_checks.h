// Checks every promise of a run_pipeline result for the reliability tests and the pipeline fuzz
// target: each requested method's cut opens into a disk (independently re-derived,
// independent_disk.h), the counts the pipeline reports agree, and each parameterization is
// finite, inside its domain and flip-free. Returns "" when all is well.
#pragma once

#include <string>

#include "independent_disk.h"
#include "pipeline/pipeline.h"

namespace hcut::reliability {

inline std::string check_method(const PipelineResult& r, const MethodResult& m, const char* name) {
  const std::string who = std::string(name) + ": ";
  if (m.cut.in_cut.size() != r.mesh.n_edges()) return who + "cut flags size differs from the edge count";
  const std::string disk = check_disk_result(r.mesh, m.cut.in_cut, m.disk);
  if (!disk.empty()) return who + disk;
  if (!m.disk_check.is_disk()) return who + "disk_check says not a disk";
  if (!(m.length >= 0) || !(m.length <= m.length_before * (1 + 1e-12) + 1e-300))
    return who + "cut length " + std::to_string(m.length) + " grew from " + std::to_string(m.length_before);
  for (const auto* p : {&m.square, &m.circle}) {
    if (!p->has_value()) continue;
    const ParamResult& q = **p;
    const bool square = q.shape == BoundaryShape::Square;
    const std::string uv = check_uv(m.disk.mesh, m.disk.boundary_loop, q.uv, square, q.bulged_chords > 0);
    if (!uv.empty())
      return who + (square ? "square: " : "circle: ") + uv + " (the map itself reports " +
             std::to_string(q.stretch.flipped) + " flipped, " + std::to_string(q.bulged_chords) +
             " bulged chords, L2 " + std::to_string(q.stretch.l2) + ")";
    if (q.stretch.flipped != 0) return who + "stretch reports flipped triangles";
    if (!std::isfinite(q.stretch.l2) || q.stretch.l2 < 1 - 1e-9) return who + "L2 stretch not finite or < 1";
  }
  return "";
}

inline std::string check_result(const PipelineResult& r, const PipelineOptions& o) {
  if (r.source < 0 || r.source >= static_cast<int>(r.mesh.n_vertices())) return "source outside the component";
  if (r.input_vertex.size() != r.mesh.n_vertices() || r.input_vertex[r.source] != o.source)
    return "input_vertex does not map the source back";
  if (r.field.vertex_distance.size() != r.mesh.n_vertices()) return "distance field size";
  for (double d : r.field.vertex_distance)
    if (!std::isfinite(d) || d < 0) return "non-finite or negative distance in the source's component";
  if (r.field.vertex_distance[r.source] != 0) return "distance at the source is not 0";
  if (o.run_gu2002 != r.gu2002.has_value() || o.run_crossing != r.crossing.has_value() ||
      o.run_tree_cotree != r.tree_cotree.has_value() || o.run_greedy_basis != r.greedy_basis.has_value())
    return "a method is missing";
  for (CutMethod m : {CutMethod::Gu2002, CutMethod::Crossing, CutMethod::TreeCotree, CutMethod::GreedyBasis})
    if (const MethodResult* mr = r.method(m)) {
      const std::string s = check_method(r, *mr, cut_method_name(m));
      if (!s.empty()) return s;
    }
  return "";
}

}  // namespace hcut::reliability
