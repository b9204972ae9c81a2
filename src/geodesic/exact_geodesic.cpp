// Exact geodesics by window propagation (MMP / Surazhsky et al. 2005); see exact_geodesic.h.
//
// Layout: windows live in a pool of fixed blocks (free lists, no per-window allocation; on big
// meshes the edges are split into groups with blocks of their own, so that the field can be built
// while the pool is freed, group by group), each edge keeps a singly linked list of its windows
// sorted by b0 (they never overlap), and a bucket queue of (key, id, version) entries
// (bucket_queue.h) orders windows and pseudo-source vertices by distance up to a tenth of an edge
// length; an entry whose version no longer matches its window is stale and skipped (lazy deletion).
// Inserting a window is one sweep along its edge's list (insert()). The paths along an edge from a
// vertex that emitted ("radial" windows) are not in the pool: they are never propagated, and
// take_field merges them into each edge's survivors (edge_windows()).
//
// The pruning filter (why it never drops a shortest path). Let w be a window with distance
// d_w(q) = sigma + |q - s|, and v a vertex whose current estimate d(v) is the length of a real path.
// On w's own edge AB (A at x = 0): d_w(x) - x is non-increasing in x (|d/dx d_w| <= 1), so
// d(A) + b1 < d_w(b1) implies d(A) + x < d_w(x) on all of [b0, b1]; for any point r that w would
// reach through x, d_w(r) = d_w(x) + |x r| > d(A) + |A x| + |x r|, the length of a real path
// (along the edge to x, then w's own segment). So no point is reached strictly shortest through w,
// and points it would reach at equal length are reached through the other path, whose windows the
// same argument never removes. Symmetrically for B with d_w(x) + x, tested at b0.
// It is applied to every new window before it is inserted (a child on an edge PQ of the face, tested
// at its far end from P and from Q, and a vertex's emission onto an opposite edge). The tests are
// strict with a relative margin of kPruneMargin, so round-off cannot make them fire on a tie.
// Measured and left out: the same test again when a window is popped, and Xin & Wang's test
// against the face's third vertex: on cow, knot, holes and a 20K-face genus-2 surface neither
// changes the field (bit for bit), on 100K faces they fire for 0.08% of the children, and they
// cost 5% of the instructions.
#include "geodesic/exact_geodesic.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geodesic/bulk_memory.h"
#include "geodesic/bucket_queue.h"
#include "geodesic/corner_angle.h"
#include "mesh/errors.h"

namespace hcut {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
// Windows narrower than kSliver * L are dropped; gaps up to kGapClose * L left by dropped slivers are
// closed in the output (the distance is 1-Lipschitz, so this moves distances by at most that much).
constexpr double kSliver = 1e-13;
constexpr double kGapClose = 1e-8;
// Ray hits within kSnap (relative) of an edge's endpoint are moved onto it, so a vertex met exactly
// by a wedge's boundary ray gets its distance despite round-off.
constexpr double kSnap = 1e-10;
// A new window replaces an old one only where it is shorter by more than this (relative): equal
// windows reached along two unfoldings keep the first one, deterministically.
constexpr double kBetterTol = 1e-12;
constexpr double kPruneMargin = 1e-11;
// Vertices with a total angle above 2π(1 - kFlatTol) are pseudo-sources (flat ones included:
// straight paths through them would otherwise only be covered in the limit).
constexpr double kFlatTol = 1e-9;
// Corners whose height is below kDegenerate times the edge length count as degenerate.
constexpr double kDegenerate = 1e-12;
// Width of the queue's buckets (bucket_queue.h), in median edge lengths: windows whose smallest
// distances differ by less than this may be propagated in either order. The median, not the mean:
// a few far outliers (a stray vertex, a spike) would make the mean, and so the buckets, as wide as the
// whole rest of the mesh, whose windows would then all come out of one bucket in last-in-first-out
// order, which costs far more propagation work than distance order.
constexpr double kBucketWidth = 0.1;

struct Geometry {
  int nv = 0, ne = 0, nf = 0;
  // Per halfedge, packed (propagating a window reads all of these for one halfedge: one cache line
  // instead of five arrays): to vertex, face (-1 outside), next halfedge, and the apex of face(h)
  // (the vertex opposite h) in the canonical frame of edge(h): x along from(2e)->to(2e), y >= 0 its
  // distance from the edge's line.
  struct Halfedge {
    int to, face, next;
    double apex_x, apex_y;
  };
  // The per-mesh and per-run arrays are BulkVectors (bulk_memory.h): on small meshes, fresh heap
  // memory for them each run was 5% of the time in page faults and heap trimming (perf, rotor.off).
  BulkVector<Halfedge> he;
  BulkVector<double> len;         // per edge
  std::vector<uint32_t> v_begin;  // CSR of outgoing halfedges per vertex
  BulkVector<int> v_out;
  std::vector<uint8_t> pseudo;    // vertex may become a pseudo-source
  std::vector<uint8_t> boundary;
  double diagonal = 0;            // of the bounding box

  int from(int h) const { return he[h ^ 1].to; }
  std::size_t bytes() const {
    return he.capacity() * sizeof(Halfedge) + len.capacity() * 8 + v_begin.capacity() * 4 +
           v_out.capacity() * 4 + pseudo.capacity() * 2;
  }
};

Geometry build_geometry(const Mesh& mesh) {
  Geometry g;
  g.nv = static_cast<int>(mesh.n_vertices());
  g.ne = static_cast<int>(mesh.n_edges());
  g.nf = static_cast<int>(mesh.n_faces());
  const int nh = 2 * g.ne;
  g.he.assign(nh, Geometry::Halfedge{-1, -1, -1, 0.0, 0.0});
  for (int h = 0; h < nh; ++h) {
    const auto hh = mesh.halfedge_handle(h);
    g.he[h].to = mesh.to_vertex_handle(hh).idx();
    g.he[h].face = mesh.face_handle(hh).idx();
    g.he[h].next = mesh.next_halfedge_handle(hh).idx();
  }
  for (int e = 0; e < g.ne; ++e) {
    if (mesh.halfedge_handle(mesh.edge_handle(e), 0).idx() != 2 * e)
      throw AlgorithmError("geodesic: unexpected OpenMesh halfedge numbering");
  }
  BulkVector<Vec3> p(g.nv);
  for (int v = 0; v < g.nv; ++v) p[v] = mesh.point(mesh.vertex_handle(v));
  if (g.nv > 0) {
    Vec3 lo = p[0], hi = p[0];
    for (const Vec3& q : p) {
      lo.minimize(q);
      hi.maximize(q);
    }
    g.diagonal = (hi - lo).norm();
  }
  g.len.resize(g.ne);
  for (int e = 0; e < g.ne; ++e) g.len[e] = (p[g.he[2 * e].to] - p[g.he[2 * e + 1].to]).norm();

  g.v_begin.assign(g.nv + 1, 0);
  for (int h = 0; h < nh; ++h) ++g.v_begin[g.from(h) + 1];
  for (int v = 0; v < g.nv; ++v) g.v_begin[v + 1] += g.v_begin[v];
  g.v_out.resize(nh);
  std::vector<uint32_t> fill(g.v_begin.begin(), g.v_begin.end() - 1);
  for (int h = 0; h < nh; ++h) g.v_out[fill[g.from(h)]++] = h;

  g.pseudo.assign(g.nv, 0);
  g.boundary.assign(g.nv, 0);
  BulkVector<double> angle(g.nv, 0.0);  // total angle, summed with approx_corner_angle
  for (int h = 0; h < nh; ++h) {
    if (g.he[h].face < 0) {
      g.boundary[g.he[h].to] = g.boundary[g.from(h)] = 1;
      continue;
    }
    const int e = h >> 1;
    const Vec3& a = p[g.he[2 * e + 1].to];
    const Vec3& b = p[g.he[2 * e].to];
    const int apex = g.he[g.he[h].next].to;
    const Vec3 ab = b - a, ac = p[apex] - a;
    const double L = g.len[e];
    if (L > 0) {
      g.he[h].apex_x = (ab | ac) / L;
      g.he[h].apex_y = (ab % ac).norm() / L;
    } else {
      g.he[h].apex_x = 0;
      g.he[h].apex_y = ac.norm();
    }
    // The corner angle at the apex (each corner is the apex of exactly one halfedge), between
    // u = from - apex and w = to - apex, whose lengths are those of the face's other two edges.
    const Vec3 u = p[g.from(h)] - p[apex], w = p[g.he[h].to] - p[apex];
    angle[apex] += approx_corner_angle((u % w).norm(), u | w);
    const double lu = g.len[g.he[g.he[h].next].next >> 1], lw = g.len[g.he[h].next >> 1];
    const double longest = std::max({L, lu, lw});
    if (L <= kDegenerate * longest || g.he[h].apex_y <= kDegenerate * longest || lu <= kDegenerate * longest ||
        lw <= kDegenerate * longest) {
      g.pseudo[apex] = g.pseudo[g.from(h)] = g.pseudo[g.he[h].to] = 1;
    }
  }
  const double threshold = 2 * kPi * (1 - kFlatTol);
  for (int v = 0; v < g.nv; ++v) {
    if (g.boundary[v] || g.pseudo[v]) {
      g.pseudo[v] = 1;
      continue;
    }
    const uint32_t corners = g.v_begin[v + 1] - g.v_begin[v];
    if (std::fabs(angle[v] - threshold) <= 2 * corners * kCornerAngleError) {
      // Too close to call with the cheap sum (flat regions): the exact one. The corner at v in the
      // face of an outgoing halfedge h is the apex of next(h).
      double exact = 0;
      for (uint32_t k = g.v_begin[v]; k < g.v_begin[v + 1]; ++k) {
        const int hn = g.he[g.v_out[k]].next;
        const Vec3 u = p[g.from(hn)] - p[v], w = p[g.he[hn].to] - p[v];
        exact += std::atan2((u % w).norm(), u | w);
      }
      angle[v] = exact;
    }
    if (angle[v] > threshold) g.pseudo[v] = 1;
  }
  return g;
}

// A window in the pool, 48 bytes (the pool is nearly all of the propagation's memory). Frame: the
// canonical frame of its edge (x from from(2e) to to(2e)), y towards face(2e + side), the face its
// paths come through. Its offset sigma and pseudo-source vertex are those of the emission it
// descends from, shared by all of that emission's windows: `src` indexes the Propagator's emission
// table (sigma and vertex per entry) instead of 12 bytes in every window.
struct Win {
  double b0, b1, sx, sy;
  int src;       // emission entry: sigma = src_sigma_[src], pseudo-source vertex = src_vertex_[src]
  int edge;
  int next;      // next window on the edge, or next free slot
  // The slot's stamp for lazy deletion in the queue. 24 bits: should it wrap, a stale queue entry
  // could pass for the slot's current window, which is then propagated early; the propagation is
  // label-correcting, so that costs order, never correctness.
  uint32_t version : 24;
  uint32_t side : 1;
  uint32_t state : 2;    // kFree, kQueued, kDone
  uint32_t emitted : 1;  // put down directly by a vertex emission (source_vertex = pseudo-source)
  uint32_t ep : 2;       // edge_p: kNoParent, or which edge of face(2 * edge + side) after this one
};
static_assert(sizeof(Win) == 48, "the window pool's record");
constexpr uint32_t kFree = 0, kQueued = 1, kDone = 2;
constexpr uint32_t kNoParent = 0, kParentNext = 1, kParentPrev = 2;

// Distance of window w with offset sigma at x, and its smallest value on [lo, hi] (distances are
// convex along the edge: at the foot of the pseudo-source clamped to the range; returning
// sigma + sy for a foot inside saves the root but costs a mispredicted branch: more instructions and
// mispredictions, cachegrind on cow).
inline double win_dist(const Win& w, double sigma, double x) {
  const double dx = x - w.sx;
  return sigma + std::sqrt(dx * dx + w.sy * w.sy);
}
inline double win_min_dist_on(const Win& w, double sigma, double lo, double hi) {
  return win_dist(w, sigma, std::clamp(w.sx, lo, hi));
}

inline double hyp(double x, double y) { return std::sqrt(x * x + y * y); }

constexpr uint32_t kVertexBit = 0x80000000u;  // queue id of a vertex emission: kVertexBit | vertex

// A piece of an edge during insertion: [b0, b1] owned by window `id` (-1: the new window).
struct Piece {
  double b0, b1;
  int id;
};

// A list of pieces that only grows (no allocation once it is big enough) and whose push_back is
// inlined: std::vector's was an out-of-line call in the hottest loop (2% of all instructions).
class PieceList {
 public:
  void clear() { n_ = 0; }
  bool empty() const { return n_ == 0; }
  Piece& back() { return data_[n_ - 1]; }
  void push_back(const Piece& p) {
    if (n_ == data_.size()) grow();
    data_[n_++] = p;
  }
  Piece* begin() { return data_.data(); }
  Piece* end() { return data_.data() + n_; }
  const Piece* begin() const { return data_.data(); }
  const Piece* end() const { return data_.data() + n_; }
  std::size_t capacity() const { return data_.size(); }

 private:
  [[gnu::noinline]] void grow() { data_.resize(std::max<std::size_t>(16, 2 * data_.size())); }
  std::vector<Piece> data_;
  std::size_t n_ = 0;
};

double median_edge_length(const Geometry& g) {
  std::vector<double> len;
  len.reserve(g.len.size());
  for (double l : g.len)
    if (l > 0 && std::isfinite(l)) len.push_back(l);
  if (len.empty()) return 1.0;
  const auto mid = len.begin() + len.size() / 2;
  std::nth_element(len.begin(), mid, len.end());
  return *mid;
}

// Enough buckets for distances up to twice the bounding-box diagonal (farther keys wait in the
// queue's heap until the buckets are rebased), at least 256, at most 65,536: a small mesh should
// not clear a quarter megabyte of bucket heads per run.
std::size_t bucket_count(const Geometry& g, double width) {
  const double need = 2 * g.diagonal / width;
  std::size_t n = 256;
  while (n < 65536 && double(n) < need) n *= 2;
  return n;
}

BucketQueue make_queue(const Geometry& g) {
  const double width = kBucketWidth * median_edge_length(g);
  return BucketQueue(width, bucket_count(g, width));
}

class Propagator {
 public:
  Propagator(const Geometry& g, const ExactGeodesicOptions& opts)
      : g_(g), opts_(opts), heap_(make_queue(g)),
        merge_tol_(std::max(0.0, opts.merge_tolerance) * g.diagonal) {
    head_.assign(g.ne, -1);
    finger_.assign(g.ne, -1);
    dist_.assign(g.nv, kInf);
    emitted_at_.assign(g.nv, kInf);
    block_bits_ = g.ne >= 8192 ? 17 : 12;
    const int n_groups = std::max(1, opts.pool_groups > 0 ? std::min(opts.pool_groups, g.ne)
                                                          : g.ne >= kGroupedEdges ? kPoolGroups : 1);
    edges_per_group_ = std::max(1, (g.ne + n_groups - 1) / n_groups);
    groups_.resize(n_groups);
  }

  void run(int source, ExactGeodesicStats& st) {
    dist_[source] = 0;
    reached_ = 1;
    emit(source);
    long long pops = 0;
    while (!heap_.empty()) {
      const QueueEntry top = heap_.pop();
      // The next window to pop is usually known now: start fetching it (a cache miss per window
      // otherwise) while this one is processed.
      if (const QueueEntry* next = heap_.peek(); next && !(next->id & kVertexBit)) __builtin_prefetch(&win(next->id));
      if ((++pops & 4095) == 0) {
        opts_.progress.poll();
        opts_.progress.report("geodesic", double(reached_) / std::max(1, g_.nv));
      }
      if (top.key > opts_.stop_radius) {
        // Within a bucket keys are not sorted: stop only when the whole bucket is beyond the radius.
        stopped_ = true;
        if (heap_.lower_bound() > opts_.stop_radius) break;
        continue;
      }
      if (top.id & kVertexBit) {
        const int v = int(top.id & ~kVertexBit);
        if (top.key != dist_[v] || emitted_at_[v] <= top.key) continue;
        emit(v);
        continue;
      }
      Win& w = win(top.id);
      if (w.state != kQueued || w.version != top.version) continue;
      w.state = kDone;
      propagate(top.id);
    }
    opts_.progress.poll();
    st.windows_created = created_;
    st.windows_propagated = propagated_;
    st.windows_pruned = pruned_;
    st.pseudo_sources = emissions_;
    st.windows_merged = merged_;
    st.peak_windows = peak_alive_;
    st.queue = heap_.work();
    // The pool's slots ever used (a block's untouched tail costs no memory: its pages are never
    // faulted in), the queue, the per-edge, per-vertex and per-mesh arrays, the emission table.
    st.peak_bytes = pool_slots_ * sizeof(Win) + heap_.capacity_bytes() +
                    (head_.capacity() + finger_.capacity()) * 4 + dist_.capacity() * 16 + g_.bytes() +
                    scratch_.capacity() * sizeof(Piece) * 2 + src_sigma_.capacity() * 8 +
                    src_vertex_.capacity() * 4;
  }

  // The field: each edge's surviving windows in order along it, with the radial windows of its
  // endpoints merged in (edge_windows). Each edge's list is already in order along the edge, but
  // walking it is a chain of cache misses; so, one pool group at a time, the group's blocks are read
  // twice in order (count, then the ids per edge), the next edge's windows are prefetched by their
  // ids while this edge's list is walked, each window is copied once, straight to its place, and
  // the group's blocks are freed. (Sorting the ids by b0 instead cost 8% of the mispredicted
  // branches, cachegrind on cow.)
  GeodesicField take_field(int source) {
    GeodesicField f;
    f.source = source;
    f.complete = !stopped_;
    f.stop_radius = stopped_ ? opts_.stop_radius : 0;
    f.merge_tolerance = merge_tol_;
    f.vertex_distance.assign(dist_.begin(), dist_.end());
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
    f.windows.reserve(alive_ + alive_ / 4 + 64);
    std::size_t pool_bytes = pool_slots_ * sizeof(Win);
    take_bytes_ = 0;
    for (int gi = 0; gi < int(groups_.size()); ++gi) {
      const PoolGroup& grp = groups_[gi];
      const int e_lo = std::min(g_.ne, gi * edges_per_group_);
      const int e_hi = std::min(g_.ne, e_lo + edges_per_group_);
      const int ng = e_hi - e_lo;
      // Per edge of the group (index e - e_lo): where its ids start.
      BulkVector<uint32_t> begin(ng + 1, 0);
      const auto each_window = [&](auto&& fn) {
        for (const int b : grp.blocks)
          for (int k = 0; k < block_used_[b]; ++k) {
            const int id = (b << block_bits_) | k;
            if (win(id).state != kFree) fn(id, win(id));
          }
      };
      each_window([&](int, const Win& w) { ++begin[w.edge - e_lo + 1]; });
      for (int i = 0; i < ng; ++i) begin[i + 1] += begin[i];
      BulkVector<uint32_t> ids(begin[ng]);
      {
        BulkVector<uint32_t> fill(begin.begin(), begin.end() - 1);
        each_window([&](int id, const Win& w) { ids[fill[w.edge - e_lo]++] = uint32_t(id); });
      }
      for (int e = e_lo; e < e_hi; ++e) {
        const int i = e - e_lo;
        if (i + 2 <= ng)
          for (uint32_t j = begin[i + 1]; j < begin[i + 2]; ++j) __builtin_prefetch(&win(int(ids[j])));
        // The list holds exactly the edge's live windows: its order overwrites their ids.
        uint32_t* k = ids.data() + begin[i];
        const std::size_t n = begin[i + 1] - begin[i];
        std::size_t m = 0;
        for (int id = head_[e]; id >= 0 && m < n; id = win(id).next) k[m++] = uint32_t(id);
        if (m != n) throw AlgorithmError("geodesic: window list of edge " + std::to_string(e) + " is inconsistent");
        f.edge_begin[e] = static_cast<uint32_t>(f.windows.size());
        edge_windows(e, k, n, f.windows);
        close_gaps(f.windows.data() + f.edge_begin[e], f.windows.size() - f.edge_begin[e], g_.len[e]);
      }
      // The most this step held: the pool not yet freed, the field so far (as written: the
      // reserve's untouched tail is never faulted in), this group's ids.
      take_bytes_ = std::max(take_bytes_, pool_bytes + f.windows.size() * sizeof(Window) + fixed_bytes +
                                              (ids.capacity() + begin.capacity()) * 4);
      // Freed for good when grouped (big meshes): kept in the bulk cache they would stay resident.
      for (const int b : grp.blocks) {
        bulk_free(blocks_[b].release(), blocks_[b].get_deleter().bytes, groups_.size() == 1);
        pool_bytes -= std::size_t(block_used_[b]) * sizeof(Win);
      }
    }
    f.edge_begin[g_.ne] = static_cast<uint32_t>(f.windows.size());
    return f;
  }
  // The most bytes take_field() held in pool blocks, the field and its own arrays at once.
  std::size_t take_bytes() const { return take_bytes_; }
  std::size_t pool_bytes() const { return pool_slots_ * sizeof(Win); }

 private:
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
  void edge_windows(int e, const uint32_t* keys, std::size_t n, BulkVector<Window>& out) {
    const int va = g_.from(2 * e), vb = g_.he[2 * e].to;
    const double L = g_.len[e];
    const double sa = emitted_at_[va], sb = emitted_at_[vb];
    const auto put = [&](const Win& w, double b0, double b1) {
      Window o;
      o.b0 = b0;
      o.b1 = b1;
      o.sx = w.sx;
      o.sy = w.sy;
      o.sigma = src_sigma_[w.src];
      o.face_p = g_.he[2 * e + w.side].face;
      o.edge_p = edge_p(w);
      o.pseudo_source = src_vertex_[w.src];
      o.source_vertex = w.emitted ? o.pseudo_source : -1;
      out.push_back(o);
    };
    if (sa == kInf && sb == kInf) {
      for (std::size_t k = 0; k < n; ++k) {
        const Win& w = win(int(keys[k]));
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
      const Win& w = win(int(keys[k]));
      return radial_loses(r, sr, w, sigma(w), w.b0, w.b1);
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
      const Win& w = win(int(keys[k]));
      fill_gap(x, w.b0);
      x = std::max(x, w.b1);
      // Where each radial window is shorter than w (A's parts all left of B's).
      scratch_.clear();
      local_.clear();
      const double sw = sigma(w);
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

  static void close_gaps(Window* w, std::size_t n, double L) {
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

  // A slot for a window on edge e, from e's group.
  int alloc(int e) {
    PoolGroup& grp = groups_[group_of(e)];
    int id;
    if (grp.free >= 0) {
      id = grp.free;
      grp.free = win(id).next;
    } else {
      if (grp.block < 0 || block_used_[grp.block] == (1 << block_bits_)) {
        grp.block = int(blocks_.size());
        blocks_.emplace_back(new_block());
        block_used_.push_back(0);
        grp.blocks.push_back(grp.block);
      }
      id = (grp.block << block_bits_) | block_used_[grp.block]++;
      ++pool_slots_;
      win(id).version = 0;
    }
    ++alive_;
    peak_alive_ = std::max(peak_alive_, alive_);
    ++created_;
    return id;
  }
  void release(int id) {
    Win& w = win(id);
    PoolGroup& grp = groups_[group_of(w.edge)];
    w.state = kFree;
    ++w.version;
    w.next = grp.free;
    grp.free = id;
    --alive_;
  }
  void push_window(int id) {
    Win& w = win(id);
    heap_.push(QueueEntry{min_dist(w), uint32_t(id), w.version});
  }

  void update_vertex(int v, double d) {
    if (!(d < dist_[v])) return;
    if (dist_[v] == kInf) ++reached_;
    dist_[v] = d;
    // A pseudo-source is (re-)emitted only for a real improvement since its last emission.
    if (g_.pseudo[v] && (emitted_at_[v] == kInf || d < emitted_at_[v] - 1e-13 * emitted_at_[v])) {
      heap_.push(QueueEntry{d, kVertexBit | uint32_t(v), 0});
    }
  }

  // Vertex v at distance dist_[v] sends a window onto the opposite edge of each face around it
  // (and paths along its edges: radial windows, added by take_field).
  void emit(int v) {
    const double s = dist_[v];
    emitted_at_[v] = s;
    ++emissions_;
    const int src = new_src(s, v);
    for (uint32_t k = g_.v_begin[v]; k < g_.v_begin[v + 1]; ++k) {
      const int h = g_.v_out[k];
      // The path along the edge: its radial window is added to the field at the end
      // (edge_windows), where it is compared only with the windows that survived.
      update_vertex(g_.he[h].to, s + g_.len[h >> 1]);
      if (g_.he[h].face < 0) continue;
      const int ho = g_.he[h].next;
      const int eo = ho >> 1;
      Win o{};
      o.b0 = 0;
      o.b1 = g_.len[eo];
      o.sx = g_.he[ho].apex_x;
      o.sy = g_.he[ho].apex_y;
      o.src = src;
      o.edge = eo;
      o.ep = kNoParent;
      o.side = ho & 1;
      o.emitted = 1;
      // Most emissions reach faces the wavefront has already swept: the filter drops
      // about two thirds of these windows (cow, knot, holes, elephant-with-holes: 63-67%) before
      // they are compared with the edge's windows.
      filter_and_insert(o, s);
    }
  }

  // The filter of the comment at the top, then insert(): window c is dropped when it is beaten on
  // its whole range by the path along its edge from one of the edge's endpoints (its endpoints'
  // distances still count for the vertices).
  // sc is c's offset sigma.
  void filter_and_insert(const Win& c, double sc) {
    const int e = c.edge;
    const double L = g_.len[e];
    const double d0 = win_dist(c, sc, c.b0), d1 = win_dist(c, sc, c.b1);
    const int a = g_.from(2 * e), b = g_.he[2 * e].to;
    if (opts_.prune && (dist_[a] + c.b1 < d1 - kPruneMargin * d1 || dist_[b] + (L - c.b0) < d0 - kPruneMargin * d0)) {
      ++pruned_;
      if (c.b0 <= 0) update_vertex(a, d0);
      if (c.b1 >= L) update_vertex(b, d1);
      return;
    }
    insert(c, sc, d0, d1);
  }

  // Where window `a` is shorter than window `b` by more than the tolerance, on [lo, hi]: appends
  // the maximal sub-intervals to `out`. The two distance functions are equal at the roots of a
  // quadratic (squaring twice); between consecutive roots the sign is read at the midpoint.
  static void better_parts(const Win& a, double sa, const Win& b, double sb, double lo, double hi,
                           PieceList& out) {
    // u = x - b.sx; d_a = sa + sqrt((u-p)^2 + ha^2), d_b = sb + sqrt(u^2 + hb^2). With
    // delta = sb - sa: sqrt((u-p)^2 + ha^2) = delta + sqrt(u^2 + hb^2); squaring once gives
    // alpha u + beta = 2 delta sqrt(u^2 + hb^2), twice a quadratic. For delta = 0 the root of the
    // linear equation is the only one (and the quadratic's double root, which round-off can lose),
    // so it is always added as a candidate cut: extra cuts are harmless, the midpoint test decides.
    const double p = a.sx - b.sx;
    const double delta = sb - sa;
    const double alpha = -2 * p;
    const double beta = p * p + a.sy * a.sy - b.sy * b.sy - delta * delta;
    const double qa = alpha * alpha - 4 * delta * delta;
    const double qb = 2 * alpha * beta;
    const double qc = beta * beta - 4 * delta * delta * b.sy * b.sy;
    double roots[3];
    int nr = 0;
    if (alpha != 0) roots[nr++] = -beta / alpha;
    if (qa != 0) {
      const double disc = qb * qb - 4 * qa * qc;
      if (disc >= 0) {
        const double sq = std::sqrt(disc);
        const double q = -0.5 * (qb + (qb >= 0 ? sq : -sq));
        roots[nr++] = q / qa;
        if (q != 0) roots[nr++] = qc / q;
      }
    } else if (qb != 0) {
      roots[nr++] = -qc / qb;
    }
    // At most three roots: sorted by compare-exchange, not a call to std::sort.
    const auto order = [&](int i, int j) {
      const double x = std::min(roots[i], roots[j]), y = std::max(roots[i], roots[j]);
      roots[i] = x;
      roots[j] = y;
    };
    if (nr >= 2) order(0, 1);
    if (nr == 3) {
      order(1, 2);
      order(0, 1);
    }
    double cut[5];
    int nc = 0;
    cut[nc++] = lo;
    for (int i = 0; i < nr; ++i) {
      const double x = roots[i] + b.sx;
      cut[nc] = x;  // kept when it is inside and increasing (no branch: the roots fall anywhere)
      nc += int(x > cut[nc - 1]) & int(x < hi);
    }
    cut[nc++] = hi;
    for (int i = 0; i + 1 < nc; ++i) {
      const double s = cut[i], t = cut[i + 1];
      if (!(t > s)) continue;
      const double m = 0.5 * (s + t);
      const double da = win_dist(a, sa, m), db = win_dist(b, sb, m);
      if (da < db - kBetterTol * db) {
        if (!out.empty() && out.back().b1 >= s) out.back().b1 = t;
        else out.push_back(Piece{s, t, -1});
      }
    }
  }

  // better_parts, answered from bounds when one window clearly dominates on [lo, hi] (three in four
  // overlaps: the new window loses everywhere). Distances are convex along the edge, so a window's
  // minimum on [lo, hi] is at its foot clamped to the range and its maximum at an end. When the new
  // window's minimum is at least the old one's maximum, no midpoint test of better_parts can pass
  // (it needs a margin of kBetterTol, far above round-off); when its maximum is below the old one's
  // minimum by the margin, every one passes and the pieces merge into [lo, hi]. So the answer is the
  // same as better_parts', bit for bit. c_lo and c_hi are c's distances at lo and hi (the caller
  // often knows them already).
  static void compare_on(const Win& c, double sc, const Win& w, double sw, double lo, double hi,
                         double c_lo, double c_hi, PieceList& out) {
    // (sigma + sy is the distance at the foot, bit for bit: the correctly rounded root of a
    // correctly rounded square is the number itself.)
    const double c_min = c.sx <= lo ? c_lo : c.sx >= hi ? c_hi : sc + c.sy;
    const double w_lo = win_dist(w, sw, lo), w_hi = win_dist(w, sw, hi);
    if (c_min >= std::max(w_lo, w_hi)) return;
    const double w_min = win_min_dist_on(w, sw, lo, hi);
    const double c_max = std::max(c_lo, c_hi);
    if (c_max < w_min - kBetterTol * w_min) {
      out.push_back(Piece{lo, hi, -1});
      return;
    }
    better_parts(c, sc, w, sw, lo, hi, out);
  }

  // A radial window c (distance s + |x - sx| with sx = 0 or L) against any window w on [lo, hi]:
  // c - w is monotone there (c's slope is +1 or -1, |w's| is at most 1), so when c is not shorter at
  // the end nearer c's vertex it is nowhere shorter, and compare_on would find no piece.
  static bool radial_loses(const Win& c, double sc, const Win& w, double sw, double lo, double hi) {
    const double x = c.sx <= lo ? lo : hi;
    return win_dist(c, sc, x) >= win_dist(w, sw, x);
  }

  // Inserts candidate window c on its edge: each point keeps the shorter of c and what is there.
  // sc is c's offset sigma, d0 and d1 its distances at c.b0 and c.b1.
  void insert(const Win& c, double sc, double d0, double d1) {
    const int e = c.edge;
    const double L = g_.len[e];
    if (c.b0 <= 0) update_vertex(g_.from(2 * e), d0);
    if (c.b1 >= L) update_vertex(g_.he[2 * e].to, d1);
    const double minw = kSliver * L;
    if (!(c.b1 - c.b0 > minw)) return;  // also zero-length edges and NaN ranges

    // Windows overlapping (c.b0, c.b1), between `before` (last one entirely left) and `after`.
    // The walk starts at the edge's finger (where the last insertion on it began) when that window
    // is still on the edge and left of c: on big meshes an edge holds dozens of windows, and the
    // walk from the head was a chain of cache misses (8.9 steps per insertion at 100K faces, 2.8
    // with the finger).
    int before = -1, cur = head_[e];
    if (const int f = finger_[e]; f >= 0) {
      const Win& fw = win(f);
      if (fw.state != kFree && fw.edge == e && fw.b1 <= c.b0) {
        before = f;
        cur = fw.next;
      }
    }
    while (cur >= 0 && win(cur).b1 <= c.b0) {
      before = cur;
      cur = win(cur).next;
    }
    if (cur < 0 || win(cur).b0 >= c.b1) {  // nothing overlaps: the common case after the first
      const int id = alloc(e);
      const uint32_t ver = win(id).version;
      win(id) = c;
      win(id).version = ver;  // the slot's stamp, bumped in finish_new
      finish_new(id, before, cur);
      finger_[e] = before;
      if (merge_tol_ > 0) merge_around(e, before, cur);
      return;
    }
    // One sweep along the edge over the old windows overlapping c (sorted, disjoint): local_
    // collects, in order, what each part of the edge ends up holding: an old window (id >= 0, kept,
    // trimmed or split) or c (id = -1: gaps between old windows and where c is better). c's pieces
    // get their pool slots after the sweep, in order, as trimmed old windows do during it.
    local_.clear();
    const auto add_new = [&](double a, double b) {
      if (!(b > a)) return;
      if (!local_.empty() && local_.back().id == -1 && local_.back().b1 == a) local_.back().b1 = b;
      else local_.push_back(Piece{a, b, -1});
    };
    double x = c.b0;  // c's range left of x is settled
    int after = cur;
    while (after >= 0 && win(after).b0 < c.b1) {
      const int o = after;
      after = win(o).next;
      Win& w = win(o);
      const double lo = std::max(w.b0, c.b0), hi = std::min(w.b1, c.b1);
      add_new(x, lo);  // the gap before w inside c's range
      scratch_.clear();
      if (hi > lo)
        compare_on(c, sc, w, sigma(w), lo, hi, lo == c.b0 ? d0 : win_dist(c, sc, lo),
                   hi == c.b1 ? d1 : win_dist(c, sc, hi), scratch_);
      if (scratch_.empty()) {
        local_.push_back(Piece{w.b0, w.b1, o});
        x = std::max(x, hi);
        continue;
      }
      // w keeps [w.b0, w.b1] minus scratch_ (parts no wider than a sliver are dropped); c takes scratch_.
      const bool queued = w.state == kQueued;
      int kept = 0;
      const auto keep_old = [&](double a, double b) {
        if (!(b - a > minw)) return;
        int id = o;
        if (kept++ == 0) {
          // A queued window whose smallest distance survives the trim keeps its queue entry (same
          // key, same id: the order of the queue is unchanged); otherwise it is queued again.
          const double key_before = min_dist(w);
          w.b0 = a;
          w.b1 = b;
          if (min_dist(w) == key_before) {
            local_.push_back(Piece{a, b, id});
            return;
          }
          ++w.version;
        } else {
          id = alloc(e);
          const uint32_t ver = win(id).version + 1;
          win(id) = win(o);
          win(id).version = ver;
          win(id).b0 = a;
          win(id).b1 = b;
        }
        if (queued) push_window(id);
        local_.push_back(Piece{a, b, id});
      };
      const double wb0 = w.b0, wb1 = w.b1;
      double start = wb0;
      for (const Piece& sp : scratch_) {
        keep_old(start, sp.b0);
        add_new(sp.b0, sp.b1);
        start = sp.b1;
      }
      keep_old(start, wb1);
      if (kept == 0) release(o);
      x = std::max(x, hi);
    }
    add_new(x, c.b1);
    // One pass in order: c's pieces get their slots (slivers are dropped) and the edge is relinked.
    int prev = before;
    for (const Piece& p : local_) {
      int id = p.id;
      if (id == -1) {
        if (!(p.b1 - p.b0 > minw)) continue;  // a sliver of c: dropped
        id = alloc(e);
        Win& n = win(id);
        const uint32_t ver = n.version + 1;
        n = c;
        n.version = ver;
        n.b0 = p.b0;
        n.b1 = p.b1;
        n.state = kQueued;
        push_window(id);
      }
      if (prev < 0) head_[e] = id;
      else win(prev).next = id;
      prev = id;
    }
    if (prev < 0) head_[e] = after;
    else win(prev).next = after;
    finger_[e] = before;
    if (merge_tol_ > 0) merge_around(e, before, after);
  }

  // Approximate algorithm (merge_tolerance > 0): tries to merge each pair of neighbours on edge e
  // from `before` (or the edge's first window) up to and including `after`, the stretch insert()
  // just rewrote.
  void merge_around(int e, int before, int after) {
    int cur = before >= 0 ? before : head_[e];
    while (cur >= 0 && cur != after) {
      const int nxt = win(cur).next;
      if (nxt < 0) break;
      if (try_merge(cur, nxt)) {
        if (nxt == after) break;
        continue;  // cur grew: try it with its new neighbour
      }
      cur = nxt;
    }
  }

  // Surazhsky et al. 2005, window merging: windows a and b, adjacent on one edge, both queued, both through
  // the same face, become one window on [a.b0, b.b1] whose pseudo-source is at the distances
  // d_a(a.b0) - sigma and d_b(b.b1) - sigma from the two outer ends (two circles meet), for sigma
  // one of the two windows' offsets; kept when it changes the distance at the junction and at the
  // midpoints and quarter points of both windows by at most merge_tol_.
  bool try_merge(int ia, int ib) {
    Win& a = win(ia);
    Win& b = win(ib);
    if (a.state != kQueued || b.state != kQueued || a.side != b.side || a.b1 != b.b0)
      return false;
    const double x0 = a.b0, xm = a.b1, x1 = b.b1;
    const double sa = sigma(a), sb = sigma(b);
    const auto da = [&](double x) { return win_dist(a, sa, x); };
    const auto db = [&](double x) { return win_dist(b, sb, x); };
    const double d0 = da(x0), d1 = db(x1);
    const double ma = 0.5 * (x0 + xm), mb = 0.5 * (xm + x1);
    const double da_m = da(ma), db_m = db(mb), dj = da(xm), dj_b = db(xm);
    double best_err = merge_tol_;
    bool found = false;
    double bsx = 0, bsy = 0, bsigma = 0;
    bool from_a = true;
    for (int k = 0; k < 2; ++k) {
      const double sg = k == 0 ? sa : sb;
      const double r0 = d0 - sg, r1 = d1 - sg;
      if (!(r0 >= 0 && r1 >= 0)) continue;
      const double sx = (r0 * r0 - r1 * r1 + x1 * x1 - x0 * x0) / (2 * (x1 - x0));
      const double h2 = r0 * r0 - (sx - x0) * (sx - x0);
      if (!(h2 >= 0)) continue;
      Win m = a;
      m.sx = sx;
      m.sy = std::sqrt(h2);
      const auto dm = [&](double x) { return win_dist(m, sg, x); };
      // Coverage: beyond the edge, the merged window's outer rays must not turn inwards of the
      // originals' (ray through x0 at least as far left as a's, through x1 as far right as b's),
      // so the region its children cover contains what a's and b's would have covered. Otherwise
      // parts of the next faces can be left to no window at all.
      if ((x0 - m.sx) * a.sy > (x0 - a.sx) * m.sy || (x1 - m.sx) * b.sy < (x1 - b.sx) * m.sy) continue;
      double err = std::max({std::fabs(dm(xm) - dj), std::fabs(dm(xm) - dj_b), std::fabs(dm(ma) - da_m),
                             std::fabs(dm(mb) - db_m)});
      for (int q = 1; q < 4 && err <= best_err; q += 2) {  // quarter points of both windows
        const double xa = x0 + 0.25 * q * (xm - x0), xb = xm + 0.25 * q * (x1 - xm);
        err = std::max({err, std::fabs(dm(xa) - da(xa)), std::fabs(dm(xb) - db(xb))});
      }
      if (err <= best_err) {
        best_err = err;
        found = true;
        bsx = m.sx;
        bsy = m.sy;
        bsigma = sg;
        from_a = k == 0;
      }
    }
    if (!found) return false;
    // Provenance: the face is the same; the parent edge and pseudo-source vertex of the wider part.
    const bool a_wider = (a.b1 - a.b0) >= (b.b1 - b.b0);
    a.ep = a_wider ? a.ep : b.ep;  // codes of the same face: comparable
    a.src = new_src(bsigma, src_vertex_[from_a ? a.src : b.src]);
    a.emitted = false;
    a.b1 = b.b1;
    a.sx = bsx;
    a.sy = bsy;
    a.next = b.next;
    ++a.version;
    release(ib);
    push_window(ia);
    ++merged_;
    return true;
  }

  void finish_new(int id, int before, int after) {
    Win& w = win(id);
    ++w.version;
    w.state = kQueued;
    w.next = after;
    if (before < 0) head_[w.edge] = id;
    else win(before).next = id;
    push_window(id);
  }

  // Propagates window id across the face on the side away from its pseudo-source.
  void propagate(int id) {
    const Win w = win(id);
    const int e = w.edge;
    const int ht = 2 * e + 1 - w.side;
    const int face = g_.he[ht].face;
    if (face < 0) return;
    const double L = g_.len[e];
    const int va = g_.from(2 * e);
    ++propagated_;
    // Target face in this frame: A = (0, 0), B = (L, 0), C = (cx, -cy) with cy >= 0.
    const double cx = g_.he[ht].apex_x, cy = g_.he[ht].apex_y;
    const int n1 = g_.he[ht].next, n2 = g_.he[n1].next;
    const int vc = g_.he[n1].to;
    // Halfedges of the target face on AC and CB.
    const int after_ht[2] = {n2, n1};  // selected by index: ht's parity is a coin toss
    const int hac = after_ht[ht & 1];
    const int hcb = after_ht[1 - (ht & 1)];
    const double sx = w.sx, sy = w.sy, sw = sigma(w);
    const bool flat = cy <= kDegenerate * std::max(L, std::fabs(cx));
    const double snap = kSnap * L;
    double xc;  // where the ray from s through C crosses AB
    bool on_edge = false;  // s lies on AB inside [b0, b1]: it sees the whole face
    if (flat) {
      xc = cx;
    } else if (sy > kDegenerate * L) {
      xc = sx + (cx - sx) * sy / (sy + cy);
    } else if (sx > w.b0 && sx < w.b1) {
      xc = sx;
      on_edge = true;
    } else {
      return;  // s on the edge's line outside the window: its rays graze the face
    }
    // Rays that miss C by round-off still give C its distance (the distance is 1-Lipschitz).
    if (xc >= w.b0 - snap && xc <= w.b1 + snap) update_vertex(vc, sw + hyp(cx - sx, cy + sy));
    if (on_edge) {
      make_child(w, sw, hac, 0, 0, cx, -cy, 0.0, 1.0, va);
      make_child(w, sw, hcb, cx, -cy, L, 0, 0.0, 1.0, vc);
      return;
    }

    // Edge AC: t in [0, 1] from A to C; rays through b in [b0, min(b1, xc)].
    if (w.b0 < xc) {
      const double lo = w.b0, hi = std::min(w.b1, xc);
      auto t_ac = [&](double b) {
        if (flat) return cx != 0 ? std::clamp(b / cx, 0.0, 1.0) : 0.0;
        const double den = sy * cx + cy * (sx - b);
        if (!(den > 0)) return 1.0;
        return std::clamp(sy * b / den, 0.0, 1.0);
      };
      make_child(w, sw, hac, 0, 0, cx, -cy, t_ac(lo), t_ac(hi), va);
    }
    // Edge CB: t in [0, 1] from C to B; rays through b in [max(b0, xc), b1].
    if (w.b1 > xc) {
      const double lo = std::max(w.b0, xc), hi = w.b1;
      auto t_cb = [&](double b) {
        if (flat) return (L - cx) != 0 ? std::clamp((b - cx) / (L - cx), 0.0, 1.0) : 1.0;
        const double den = sy * (L - cx) + cy * (b - sx);
        if (!(den > 0)) return 0.0;
        return std::clamp((sy * (b - cx) + cy * (b - sx)) / den, 0.0, 1.0);
      };
      make_child(w, sw, hcb, cx, -cy, L, 0, t_cb(lo), t_cb(hi), vc);
    }
  }

  // Child window of w on the edge of halfedge h (in the target face), whose segment runs from P=(px,py)
  // (vertex vp) to Q=(qx,qy) in w's frame; [t0, t1] is the part seen, as fractions from P to Q.
  // w_sigma is w's offset (its children share it).
  void make_child(const Win& w, double w_sigma, int h, double px, double py, double qx, double qy, double t0,
                  double t1, int vp) {
    const int e = h >> 1;
    const double L = g_.len[e];
    // Canonical frame of e: origin at from(2e). Is P that origin?
    const bool p_is_origin = g_.from(2 * e) == vp;
    // Selected by index, not by branches: which end is the origin is a coin toss per child.
    const double ends[2][2] = {{px, py}, {qx, qy}};
    const int io = p_is_origin ? 0 : 1;
    const double ox = ends[io][0], oy = ends[io][1];
    const double ex = ends[1 - io][0], ey = ends[1 - io][1];
    double ux = ex - ox, uy = ey - oy;
    const double ul = hyp(ux, uy);
    if (!(ul > 0)) return;
    ux /= ul;
    uy /= ul;
    Win c{};
    const double rx = w.sx - ox, ry = w.sy - oy;
    c.sx = rx * ux + ry * uy;
    c.sy = std::fabs(ux * ry - uy * rx);
    c.src = w.src;
    c.edge = e;
    // h is c's halfedge in the target face; w's edge is one of that face's other two.
    c.ep = (g_.he[h].next >> 1) == w.edge ? kParentNext : kParentPrev;
    c.side = h & 1;
    c.emitted = 0;
    // Snapped by index selects: whether a child starts or ends at a vertex is a coin toss.
    const double t0s[2] = {t0, 0.0}, t1s[2] = {t1, 1.0};
    t0 = t0s[int(t0 <= kSnap)];
    t1 = t1s[int(t1 >= 1 - kSnap)];
    // A snapped end is exactly its vertex: 0 * L = 0 and 1 * L = L.
    const double xs[2][2] = {{t0 * L, t1 * L}, {(1 - t1) * L, (1 - t0) * L}};
    c.b0 = std::max(0.0, xs[io][0]);
    c.b1 = std::min(L, xs[io][1]);
    if (!(c.b1 > c.b0)) {
      // A single point: it can still be a vertex (the apex).
      if (c.b0 <= 0) update_vertex(g_.from(2 * e), win_dist(c, w_sigma, 0));
      if (c.b1 >= L) update_vertex(g_.he[2 * e].to, win_dist(c, w_sigma, L));
      return;
    }
    filter_and_insert(c, w_sigma);
  }

  // The emission table: every window descends from one vertex emission (or, approximate mode only,
  // a merge) and shares its offset and pseudo-source vertex.
  int new_src(double sigma, int vertex) {
    src_sigma_.push_back(sigma);
    src_vertex_.push_back(vertex);
    return int(src_sigma_.size()) - 1;
  }
  double sigma(const Win& w) const { return src_sigma_[w.src]; }
  double min_dist(const Win& w) const { return win_min_dist_on(w, sigma(w), w.b0, w.b1); }
  // The edge that held w's parent window (-1 for an emission): one of face(2 * edge + side)'s others.
  // (Selected by index: which of the three it is, is a coin toss per window.)
  int edge_p(const Win& w) const {
    const int h1 = g_.he[2 * w.edge + w.side].next;
    const int edges[3] = {-1, h1 >> 1, g_.he[h1].next >> 1};
    return edges[w.ep];
  }

  const Geometry& g_;
  const ExactGeodesicOptions& opts_;
  // Window pool in fixed blocks (uninitialised: every slot is written when allocated): no
  // reallocation or copying as it grows, indices stay valid. Blocks are 2^17 windows, exactly
  // three huge pages (6 MB, in an 8 MB allocation whose last 2 MB are never touched: 2^15 windows,
  // 1.5 MB, would end in a part of a huge page, which the kernel backs whole), on meshes big enough
  // to fill one; 192 KB on small ones, where huge pages would mostly be zeroed for nothing.
  int block_bits_ = 17;
  struct BlockFree {
    std::size_t bytes;
    void operator()(Win* p) const noexcept { bulk_free(p, bytes); }
  };
  using Block = std::unique_ptr<Win[], BlockFree>;
  Block new_block() const {
    const std::size_t bytes = sizeof(Win) << block_bits_;
    return Block(static_cast<Win*>(bulk_alloc(bytes)), BlockFree{bytes});
  }
  std::vector<Block> blocks_;
  std::vector<int> block_used_;  // slots handed out, per block
  std::size_t pool_slots_ = 0;   // slots handed out, all blocks
  // Pool groups: the windows of edges [g * edges_per_group_, (g + 1) * edges_per_group_) live in
  // group g's blocks only (edge lists and free lists stay inside a group), so take_field can free a
  // group's blocks as soon as its edges are copied into the field, and the pool and the field never
  // exist whole at the same time (the whole computation's peak: the field plus one group, not the
  // field plus the pool). One group on small meshes: the slots are then handed out exactly in the
  // order of a single pool.
  static constexpr int kPoolGroups = 8;
  static constexpr int kGroupedEdges = 65536;
  struct PoolGroup {
    int free = -1;            // free list of slots
    int block = -1;           // the block being filled
    std::vector<int> blocks;  // its blocks, indices into blocks_
  };
  std::vector<PoolGroup> groups_;
  int edges_per_group_ = 1;
  int group_of(int e) const { return e / edges_per_group_; }
  Win& win(int i) { return blocks_[i >> block_bits_][i & ((1 << block_bits_) - 1)]; }
  BulkVector<int> head_;
  BulkVector<int> finger_;  // per edge: a window to start insertion walks from, or -1
  BulkVector<double> dist_;
  BulkVector<double> emitted_at_;
  BulkVector<double> src_sigma_;  // per emission entry (new_src)
  BulkVector<int> src_vertex_;
  BucketQueue heap_;
  PieceList local_, scratch_;
  std::size_t alive_ = 0, peak_alive_ = 0;
  long long created_ = 0, propagated_ = 0, pruned_ = 0, emissions_ = 0, merged_ = 0;
  const double merge_tol_;  // absolute; 0: exact
  int reached_ = 0;
  bool stopped_ = false;
  std::size_t take_bytes_ = 0;
};

}  // namespace

GeodesicField compute_exact_geodesic(const Mesh& mesh, int source, const ExactGeodesicOptions& opts,
                                     ExactGeodesicStats* stats) {
  if (source < 0 || source >= static_cast<int>(mesh.n_vertices()))
    throw InputError("geodesic: source vertex " + std::to_string(source) + " out of range [0, " +
                     std::to_string(mesh.n_vertices()) + ")");
  for (const auto f : mesh.faces())
    if (mesh.valence(f) != 3)
      throw InputError("geodesic: face " + std::to_string(f.idx()) + " is not a triangle");
  const Geometry g = build_geometry(mesh);
  Propagator prop(g, opts);
  ExactGeodesicStats st;
  prop.run(source, st);
  GeodesicField field = prop.take_field(source);
  st.total_peak_bytes = std::max(st.peak_bytes, st.peak_bytes - prop.pool_bytes() + prop.take_bytes());
  if (stats) *stats = st;
  return field;
}

}  // namespace hcut
