// assemble_field: see detail/field_assembly.h.
#include "geodesic/detail/field_assembly.h"

#include <algorithm>
#include <string>

#include "geodesic/detail/pool_window_parent.h"
#include "geodesic/detail/tolerances.h"
#include "geodesic/detail/window_math.h"
#include "geodesic/memory_budget.h"
#include "mesh/errors.h"

namespace hcut::geodesic_detail {
namespace {

class Assembler {
 public:
  Assembler(const Geometry& g, WindowStore& store, const PropagationResult& r)
      : g_(g), store_(store), r_(r), edges_(g, store, r) {}

  // The field: each edge's surviving windows in order along it, with the radial windows of its
  // endpoints merged in (edge_windows). Each edge's list is already in order along the edge, but
  // walking it is a chain of cache misses; so, one pool group at a time, the group's blocks are read
  // twice in order (count, then the ids per edge), the next edge's windows are prefetched by their
  // ids while this edge's list is walked, each window is copied once, straight to its place, and
  // the group's blocks are freed. (Sorting the ids by b0 instead costs mispredicted branches.)
  GeodesicField run(int source, std::size_t budget_bytes, std::size_t* peak_bytes) {
    GeodesicField f;
    f.source = source;
    f.complete = !r_.stopped;
    f.stop_radius = r_.stopped ? r_.stop_radius : 0;
    f.merge_tolerance = r_.merge_tolerance;
    f.vertex_distance.assign(r_.vertex_distance.begin(), r_.vertex_distance.end());
    f.edge_length.assign(g_.len.begin(), g_.len.end());
    f.edge_vertex.resize(2 * std::size_t(g_.ne));
    f.edge_begin.assign(g_.ne + 1, 0);
    for (int e = 0; e < g_.ne; ++e) {
      f.edge_vertex[2 * e] = g_.from(2 * e);
      f.edge_vertex[2 * e + 1] = g_.he[2 * e].to;
    }
    const std::size_t fixed_bytes = f.vertex_distance.capacity() * 8 + f.edge_length.capacity() * 8 +
                                    f.edge_vertex.capacity() * 4 + f.edge_begin.capacity() * 4;
    // Radial windows add a few percent; the reserve is a guess, push_back handles the rest.
    const std::size_t alive = store_.alive();
    f.windows.reserve(alive + alive / 4 + 64);
    std::size_t pool_bytes = store_.pool_bytes();
    std::size_t most = 0;
    for (int gi = 0; gi < store_.n_groups(); ++gi) {
      const int e_lo = std::min(g_.ne, gi * store_.edges_per_group());
      const int e_hi = std::min(g_.ne, e_lo + store_.edges_per_group());
      const int ng = e_hi - e_lo;
      // Per edge of the group (index e - e_lo): where its ids start.
      BulkVector<uint32_t> begin(ng + 1, 0);
      store_.for_each_in_group(gi, [&](int, const Win& w) { ++begin[w.edge - e_lo + 1]; });
      for (int i = 0; i < ng; ++i) begin[i + 1] += begin[i];
      BulkVector<uint32_t> ids(begin[ng]);
      {
        BulkVector<uint32_t> fill(begin.begin(), begin.end() - 1);
        store_.for_each_in_group(gi, [&](int id, const Win& w) { ids[fill[w.edge - e_lo]++] = uint32_t(id); });
      }
      // The budget, before the group's windows are copied (the radial windows they gain are not
      // counted: a few percent).
      if (const std::size_t need = pool_bytes + (f.windows.size() + ids.size()) * sizeof(Window) + fixed_bytes +
                                   (ids.capacity() + begin.capacity()) * 4;
          need > budget_bytes)
        throw MemoryBudgetError(need, budget_bytes);
      for (int e = e_lo; e < e_hi; ++e) {
        const int i = e - e_lo;
        if (i + 2 <= ng)
          for (uint32_t j = begin[i + 1]; j < begin[i + 2]; ++j) __builtin_prefetch(&store_.win(int(ids[j])));
        // The list holds exactly the edge's live windows: its order overwrites their ids.
        uint32_t* k = ids.data() + begin[i];
        const std::size_t n = begin[i + 1] - begin[i];
        std::size_t m = 0;
        for (int id = store_.head(e); id >= 0 && m < n; id = store_.win(id).next) k[m++] = uint32_t(id);
        if (m != n) throw AlgorithmError("geodesic: window list of edge " + std::to_string(e) + " is inconsistent");
        f.edge_begin[e] = static_cast<uint32_t>(f.windows.size());
        edges_.append(e, k, n, f.windows);
      }
      // The most this step held: the pool not yet freed, the field so far (as written: the
      // reserve's untouched tail is never faulted in), this group's ids.
      most = std::max(
          most, pool_bytes + f.windows.size() * sizeof(Window) + fixed_bytes + (ids.capacity() + begin.capacity()) * 4);
      // Freed for good when grouped (big meshes): kept in the bulk cache they would stay resident.
      pool_bytes -= store_.free_group(gi, store_.n_groups() == 1);
    }
    f.edge_begin[g_.ne] = static_cast<uint32_t>(f.windows.size());
    if (peak_bytes) *peak_bytes = most;
    return f;
  }

 private:
  const Geometry& g_;
  WindowStore& store_;
  const PropagationResult& r_;
  EdgeAssembler edges_;
};

}  // namespace

// Appends edge e's windows to `out` in order: the pool windows `keys[0..n)` (sorted by b0) and
// the radial windows of its endpoints. The radial window of an endpoint v that emitted at
// distance s is the path along the edge, s + |x - v|; it takes a part of the edge where it is
// shorter than the window there by more than kBetterTol, and the gaps no window covers (where the
// along-edge paths are shortest: the pruning filter drops windows beaten by them).
// Radial windows are never propagated: a path that runs along the edge and then turns into a
// face is longer than v's own emission into that face, so leaving them out of the propagation
// loses nothing, and each is compared here with the few survivors at its end of the edge only.
// Why the few: s + x - d(x) is non-decreasing along the edge (d is 1-Lipschitz), so once the
// radial window of A does not win at a window's near end it wins nowhere further (ties aside,
// where the window keeps the point); the same from B's end. Between the two radial windows the
// edge splits where they are equal.
void EdgeAssembler::edge_windows(int e, const uint32_t* keys, std::size_t n, BulkVector<Window>& out) {
  const int va = g_.from(2 * e), vb = g_.he[2 * e].to;
  const double L = g_.len[e];
  const double sa = r_.emitted_at[va], sb = r_.emitted_at[vb];
  const PoolWindowParents parents(g_, e);
  const auto put = [&](const Win& w, double b0, double b1) {
    Window o;
    o.b0 = b0;
    o.b1 = b1;
    o.sx = w.sx;
    o.sy = w.sy;
    o.sigma = r_.emissions.sigma[w.src];
    const WindowParent p = parents.of(w);
    o.face_p = p.face_p;
    o.edge_p = p.edge_p;
    o.pseudo_source = r_.emissions.vertex[w.src];
    o.source_vertex = w.emitted ? o.pseudo_source : -1;
    out.push_back(o);
  };
  if (sa == kInf && sb == kInf) {
    for (std::size_t k = 0; k < n; ++k) {
      const Win& w = store_.win(int(keys[k]));
      put(w, w.b0, w.b1);
    }
    return;
  }
  const double minw = kSliver * L;
  Win ra{}, rb{};
  ra.b1 = rb.b1 = L;
  ra.sx = 0;
  rb.sx = L;
  // Where the two radial windows are equal; A's may take only [0, xm], B's only [xm, L].
  double xm = sa == kInf ? 0 : sb == kInf ? L : std::clamp(0.5 * (sb + L - sa), 0.0, L);
  // A's radial window is compared with windows [0, ka), B's with [kb, n).
  const auto loses_on = [&](const Win& r, double sr, std::size_t k) {
    const Win& w = store_.win(int(keys[k]));
    return radial_loses(r, sr, w, r_.emissions.sigma[w.src], w.b0, w.b1);
  };
  std::size_t ka = 0, kb = n;
  if (sa < kInf)
    while (ka < n && !loses_on(ra, sa, ka)) ++ka;
  if (sb < kInf)
    while (kb > 0 && !loses_on(rb, sb, kb - 1)) --kb;
  const std::size_t first = out.size();
  const auto put_radial = [&](int v, double b0, double b1) {
    if (!(b1 - b0 > minw)) return;
    const double sx = v == va ? 0.0 : L;
    if (out.size() > first) {  // the same radial window continues (a gap, then part of a window)
      Window& last = out.back();
      if (last.face_p == -1 && last.pseudo_source == v && last.sx == sx && last.b1 == b0) {
        last.b1 = b1;
        return;
      }
    }
    Window o;
    o.b0 = b0;
    o.b1 = b1;
    o.sx = sx;
    o.sy = 0;
    o.sigma = v == va ? sa : sb;
    o.face_p = -1;
    o.edge_p = -1;
    o.source_vertex = v;
    o.pseudo_source = v;
    out.push_back(o);
  };
  const auto fill_gap = [&](double x0, double x1) {
    if (sa < kInf) put_radial(va, x0, std::min(x1, xm));
    if (sb < kInf) put_radial(vb, std::max(x0, xm), x1);
  };
  double x = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Win& w = store_.win(int(keys[k]));
    fill_gap(x, w.b0);
    x = std::max(x, w.b1);
    // Where each radial window is shorter than w (A's parts all left of B's).
    scratch_.clear();
    local_.clear();
    const double sw = r_.emissions.sigma[w.src];
    if (k < ka && w.b0 < xm) {
      const double lo = w.b0, hi = std::min(w.b1, xm);
      compare_on(ra, sa, w, sw, lo, hi, win_dist(ra, sa, lo), win_dist(ra, sa, hi), scratch_);
    }
    if (k >= kb && w.b1 > xm) {
      const double lo = std::max(w.b0, xm), hi = w.b1;
      compare_on(rb, sb, w, sw, lo, hi, win_dist(rb, sb, lo), win_dist(rb, sb, hi), local_);
    }
    if (scratch_.empty() && local_.empty()) {
      put(w, w.b0, w.b1);
      continue;
    }
    double start = w.b0;
    const auto take = [&](const PieceList& parts, int v) {
      for (const Piece& p : parts) {
        if (p.b0 - start > minw) put(w, start, p.b0);
        put_radial(v, p.b0, p.b1);
        start = p.b1;
      }
    };
    take(scratch_, va);
    take(local_, vb);
    if (w.b1 - start > minw) put(w, start, w.b1);
  }
  fill_gap(x, L);
}

void EdgeAssembler::append(int e, const uint32_t* keys, std::size_t n, BulkVector<Window>& out) {
  const std::size_t first = out.size();
  edge_windows(e, keys, n, out);
  close_gaps(out.data() + first, out.size() - first, g_.len[e]);
}

GeodesicField assemble_field(const Geometry& g, WindowStore& store, const PropagationResult& result, int source,
                             std::size_t budget_bytes, std::size_t* peak_bytes) {
  return Assembler(g, store, result).run(source, budget_bytes, peak_bytes);
}

void close_gaps(Window* w, std::size_t n, double L) {
  if (n == 0) return;
  const double tol = kGapClose * L;
  if (w[0].b0 > 0 && w[0].b0 <= tol) w[0].b0 = 0;
  // Selects, not a branch: whether round-off left a tiny gap is a coin toss per pair.
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double gap = w[i + 1].b0 - w[i].b1;
    const int close = int(gap > 0) & int(gap <= tol);
    const double mid = 0.5 * (w[i].b1 + w[i + 1].b0);
    const double b1[2] = {w[i].b1, mid}, b0[2] = {w[i + 1].b0, mid};
    w[i].b1 = b1[close];
    w[i + 1].b0 = b0[close];
  }
  if (w[n - 1].b1 < L && L - w[n - 1].b1 <= tol) w[n - 1].b1 = L;
}

}  // namespace hcut::geodesic_detail
