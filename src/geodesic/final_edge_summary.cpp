// A final edge's summary (keep_field = false; see detail/propagator.h): from its windows as the
// field holds them (write_summary), or straight from its pool windows when the field would hold
// those as they are (write_pool_summary). Both give what summarize_edge_windows and
// distance_on_windows (edge_summary.h) give on the field's windows after close_gaps.
#include "geodesic/detail/gap_closed_distance.h"
#include "geodesic/detail/pool_window_parent.h"
#include "geodesic/detail/propagator.h"
#include "geodesic/detail/summarize_parents.h"

namespace hcut::geodesic_detail {

// The neighbour edges and faces summarize_edge_windows compares edge e's windows with.
EdgeNeighbours Propagator::neighbours(int e) const {
  EdgeNeighbours nb;
  for (int s = 0; s < 2; ++s) {
    const int h = 2 * e + s;
    nb.face[s] = g_.he[h].face;
    nb.edge[2 * s] = nb.edge[2 * s + 1] = -2;
    if (nb.face[s] < 0) continue;
    const int hn = g_.he[h].next;
    nb.edge[2 * s] = hn >> 1;
    nb.edge[2 * s + 1] = g_.he[hn].next >> 1;
  }
  return nb;
}

// Edge e's summary from final_windows_ (its windows as the field holds them, gaps not closed yet);
// on_final_edge gets them with the gaps closed.
void Propagator::write_summary(int e) {
  Window* begin = final_windows_.data();
  const std::size_t n = final_windows_.size();
  EdgeSummary s = summarize_edge_windows(begin, begin + n, neighbours(e));
  const double L = g_.len[e];
  s.midpoint_distance = distance_on_gap_closed(
      n, [&](std::size_t i) { return begin[i].b0; }, [&](std::size_t i) { return begin[i].b1; },
      [&](std::size_t i, double x) { return begin[i].distance_at(x); }, L, dist_[g_.from(2 * e)],
      dist_[g_.he[2 * e].to], 0.5 * L);
  summary_[e] = s;
  if (opts_.on_final_edge) {
    close_gaps(begin, n, L);
    opts_.on_final_edge(e, {begin, n});
  }
}

// Edge e's summary from its pool windows ids[0..n) (sorted along e) when neither endpoint emitted:
// the field would hold them as they are, as hcut::Window with face_p the face of their side and
// edge_p the edge their ep code names (PoolWindowParents, as EdgeAssembler::edge_windows writes
// them). The bits are summarize_parents', the one definition summarize_edge_windows also uses.
void Propagator::write_pool_summary(int e, const uint32_t* ids, std::size_t n) {
  const PoolWindowParents parents(g_, e);
  EdgeSummary s = summarize_parents(n, neighbours(e), [&](std::size_t i) { return parents.of(win(int(ids[i]))); });
  const double L = g_.len[e];
  s.midpoint_distance = distance_on_gap_closed(
      n, [&](std::size_t i) { return win(int(ids[i])).b0; }, [&](std::size_t i) { return win(int(ids[i])).b1; },
      [&](std::size_t i, double x) {
        const Win& w = win(int(ids[i]));
        return win_dist(w, sigma(w), x);
      },
      L, dist_[g_.from(2 * e)], dist_[g_.he[2 * e].to], 0.5 * L);
  summary_[e] = s;
}

}  // namespace hcut::geodesic_detail
