// The exact engine's pieces on their own (src/geodesic/detail/): window maths on hand-computed
// cases, the approximate algorithm's merge, the window store, its address space and the edge
// index, gap closing, the packed geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <new>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "geodesic/detail/address_sanitizer.h"
#include "geodesic/detail/approximate_merge.h"
#include "geodesic/detail/edge_index.h"
#include "geodesic/detail/field_assembly.h"
#include "geodesic/detail/gap_closed_distance.h"
#include "geodesic/detail/mesh_geometry.h"
#include "geodesic/detail/slot_reservation.h"
#include "geodesic/detail/tolerances.h"
#include "geodesic/detail/window_math.h"
#include "geodesic/detail/window_store.h"
#include "geodesic/edge_summary.h"
#include "mesh/shapes.h"

namespace hcut {
namespace {

using namespace geodesic_detail;

Win window(double b0, double b1, double sx, double sy) {
  Win w{};
  w.b0 = b0;
  w.b1 = b1;
  w.sx = sx;
  w.sy = sy;
  return w;
}

TEST(WindowMath, DistanceAndMinimumOnARange) {
  const Win w = window(0, 10, 3, 4);
  EXPECT_DOUBLE_EQ(win_dist(w, 1, 0), 6);  // 1 + |(0,0) - (3,4)| = 1 + 5
  EXPECT_DOUBLE_EQ(win_dist(w, 1, 3), 5);  // at the foot: sigma + sy
  EXPECT_DOUBLE_EQ(win_min_dist_on(w, 1, 0, 10), 5);
  EXPECT_DOUBLE_EQ(win_min_dist_on(w, 1, 0, 2), 1 + std::sqrt(17.0));  // foot clamped to x = 2
  EXPECT_DOUBLE_EQ(win_min_dist_on(w, 1, 6, 9), 6);                    // x = 6: 1 + sqrt(9 + 16)
  EXPECT_DOUBLE_EQ(hyp(3, 4), 5);
}

TEST(WindowMath, EqualOffsetsSplitAtTheBisector) {
  // Sources (0, 1) and (4, 1), both sigma 0: equal at x = 2.
  const Win a = window(0, 4, 0, 1), b = window(0, 4, 4, 1);
  PieceList out;
  better_parts(a, 0, b, 0, 0, 4, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].b0, 0);
  EXPECT_DOUBLE_EQ(out[0].b1, 2);
  EXPECT_EQ(out[0].id, -1);
  out.clear();
  better_parts(b, 0, a, 0, 0, 4, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].b0, 2);
  EXPECT_EQ(out[0].b1, 4);
  out.clear();
  better_parts(a, 0, a, 0, 0, 4, out);  // a window is nowhere shorter than itself
  EXPECT_TRUE(out.empty());
}

TEST(WindowMath, DifferentOffsetsSplitWhereTheDistancesMeet) {
  // a: 1 + |x| (source on the edge's line at 0, sigma 1); b: |10 - x|. Equal at 1 + x = 10 - x,
  // x = 4.5. Squaring twice also gives the spurious roots 5.05 and 5.5: the midpoint test drops them.
  const Win a = window(0, 10, 0, 0), b = window(0, 10, 10, 0);
  PieceList out;
  better_parts(a, 1, b, 0, 0, 10, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].b0, 0);
  EXPECT_NEAR(out[0].b1, 4.5, 1e-12);
  out.clear();
  better_parts(b, 0, a, 1, 0, 10, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].b0, 4.5, 1e-12);
  EXPECT_EQ(out[0].b1, 10);
  // Restricted to a range where one side wins throughout.
  out.clear();
  better_parts(a, 1, b, 0, 5, 10, out);
  EXPECT_TRUE(out.empty());
}

TEST(WindowMath, TwoCrossingsGiveAMiddlePiece) {
  // a: sigma 0 from (5, 1); b: sigma 1.5 from (5, 0), i.e. 1.5 + |x - 5|. a = sqrt((x-5)^2 + 1) is
  // shorter near x = 5 (1 < 1.5) and longer far away; equal where sqrt(u^2 + 1) = 1.5 + |u|:
  // never for |u| >= 0, since sqrt(u^2 + 1) <= 1 + |u| < 1.5 + |u|. So a wins everywhere.
  const Win a = window(0, 10, 5, 1), b = window(0, 10, 5, 0);
  PieceList out;
  better_parts(a, 0, b, 1.5, 0, 10, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].b0, 0);
  EXPECT_EQ(out[0].b1, 10);
  // b with sigma 0.5: 0.5 + |u| against sqrt(u^2 + 1): equal at u^2 + 1 = 0.25 + |u| + u^2,
  // |u| = 0.75. a is shorter for |u| > 0.75 (on both sides), b in [4.25, 5.75].
  out.clear();
  better_parts(b, 0.5, a, 0, 0, 10, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].b0, 4.25, 1e-12);
  EXPECT_NEAR(out[0].b1, 5.75, 1e-12);
  out.clear();
  better_parts(a, 0, b, 0.5, 0, 10, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].b0, 0);
  EXPECT_NEAR(out[0].b1, 4.25, 1e-12);
  EXPECT_NEAR(out[1].b0, 5.75, 1e-12);
  EXPECT_EQ(out[1].b1, 10);
}

TEST(WindowMath, CompareOnIsBetterPartsBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int pieces_seen = 0;
  for (int k = 0; k < 20000; ++k) {
    const Win c = window(0, 1, 2 * u(rng) - 0.5, u(rng)), w = window(0, 1, 2 * u(rng) - 0.5, u(rng));
    const double sc = 0.3 * u(rng), sw = 0.3 * u(rng);
    double lo = u(rng), hi = u(rng);
    if (lo > hi) std::swap(lo, hi);
    if (!(hi > lo)) continue;
    PieceList a, b;
    better_parts(c, sc, w, sw, lo, hi, a);
    compare_on(c, sc, w, sw, lo, hi, win_dist(c, sc, lo), win_dist(c, sc, hi), b);
    ASSERT_EQ(a.size(), b.size()) << k;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].b0, b[i].b0) << k;
      ASSERT_EQ(a[i].b1, b[i].b1) << k;
    }
    pieces_seen += int(a.size());
  }
  EXPECT_GT(pieces_seen, 1000);  // the cases are not all "no piece"
}

TEST(WindowMath, RadialWindowLosesOnlyWhenNotShorterAtItsVertex) {
  // Radial window of A (x = 0) at distance 1: 1 + x. w: sigma 0 from (3, 1).
  const Win ra = window(0, 4, 0, 0), w = window(0, 4, 3, 1);
  // At x = 0: radial 1, w sqrt(10) > 1: the radial window is shorter near A.
  EXPECT_FALSE(radial_loses(ra, 1, w, 0, 0, 4));
  // At distance 4: radial 4 + x >= w everywhere (w <= sqrt(10) + x).
  EXPECT_TRUE(radial_loses(ra, 4, w, 0, 0, 4));
  PieceList out;
  compare_on(ra, 4, w, 0, 0, 4, 4, 8, out);
  EXPECT_TRUE(out.empty());
  // Radial window of B (x = 4) at distance 0.1: shorter near B, so it does not lose.
  const Win rb = window(0, 4, 4, 0);
  EXPECT_FALSE(radial_loses(rb, 0.1, w, 0, 0, 4));
}

TEST(ApproximateMerge, TwoHalvesOfOneWindowMergeBackIntoIt) {
  // One window (source (3, 4), sigma 0.5) split at x = 3; its distances at x = 0 and 6 are 5.5.
  Win a = window(0, 3, 3, 4), b = window(3, 6, 3, 4);
  MergedSource m;
  ASSERT_TRUE(merge_windows(a, 0.5, b, 0.5, 1e-9, m));
  EXPECT_NEAR(m.sx, 3, 1e-12);
  EXPECT_NEAR(m.sy, 4, 1e-12);
  EXPECT_EQ(m.sigma, 0.5);
}

TEST(ApproximateMerge, DifferentSourcesMergeOnlyWithinTheTolerance) {
  // Sources (1, 2) and (3, 2), sigma 0, windows meeting at their bisector x = 2.
  const Win a = window(0, 2, 1, 2), b = window(2, 4, 3, 2);
  MergedSource m;
  EXPECT_FALSE(merge_windows(a, 0, b, 0, 1e-6, m));
  // The best single source (2, h) with the outer ends exact: h^2 + 4 = 5, h = 1; at the junction
  // it gives 1 against sqrt(5) ~ 2.236: accepted only with a tolerance above that change.
  ASSERT_TRUE(merge_windows(a, 0, b, 0, 2.0, m));
  EXPECT_NEAR(m.sx, 2, 1e-12);
  EXPECT_NEAR(m.sy, 1, 1e-12);
  // Its distances at the outer ends are the originals'.
  const Win merged = window(0, 4, m.sx, m.sy);
  EXPECT_NEAR(win_dist(merged, m.sigma, 0), win_dist(a, 0, 0), 1e-12);
  EXPECT_NEAR(win_dist(merged, m.sigma, 4), win_dist(b, 0, 4), 1e-12);
}

// The edge index against a plain vector per edge: random replacements (insertions, removals,
// stretches rewritten with more or fewer entries), spans growing across several sizes, edges
// cleared and their spans reused by others.
TEST(EdgeIndex, ReplaceAndClearMatchAVectorPerEdge) {
  const int n_edges = 7;
  EdgeIndex index(n_edges);
  ASSERT_TRUE(index.enabled());
  EXPECT_FALSE(EdgeIndex().enabled());
  std::vector<std::vector<EdgeIndex::Entry>> model(n_edges);
  std::mt19937 rng(5);
  uint32_t next_id = 0;
  for (int step = 0; step < 4000; ++step) {
    const int e = int(rng() % n_edges);
    auto& v = model[e];
    if (rng() % 50 == 0) {
      index.clear(e);
      v.clear();
    } else {
      const uint32_t i = v.empty() ? 0 : uint32_t(rng() % (v.size() + 1));
      const uint32_t m = uint32_t(std::min<std::size_t>(rng() % 3, v.size() - i));
      std::vector<EdgeIndex::Entry> with(rng() % 4);
      for (auto& w : with) w = EdgeIndex::Entry{double(next_id) * 0.5, next_id++};
      index.replace(e, i, m, with.data(), uint32_t(with.size()));
      v.erase(v.begin() + i, v.begin() + i + m);
      v.insert(v.begin() + i, with.begin(), with.end());
    }
    for (int f = 0; f < n_edges; ++f) {
      ASSERT_EQ(index.size(f), model[f].size()) << "edge " << f << " step " << step;
      for (std::size_t k = 0; k < model[f].size(); ++k) {
        ASSERT_EQ(index.begin(f)[k].id, model[f][k].id) << "edge " << f << " step " << step;
        ASSERT_EQ(index.begin(f)[k].b1, model[f][k].b1);
      }
    }
  }
  std::size_t most = 0;
  for (const auto& v : model) most = std::max(most, v.size());
  EXPECT_GT(most, std::size_t(8));  // some span outgrew the first two sizes
}

TEST(WindowStore, SlotsAreReusedWithinTheirGroupOnly) {
  WindowStore s(100, 2);  // edges 0..49 in group 0, 50..99 in group 1
  ASSERT_EQ(s.n_groups(), 2);
  EXPECT_EQ(s.edges_per_group(), 50);
  const auto put = [&](int e) {
    const int id = s.alloc(e);
    Win& w = s.win(id);
    const uint32_t version = w.version;
    w = window(0, 1, 0, 0);
    w.version = version;
    w.edge = e;
    w.state = kQueued;
    return id;
  };
  const int a = put(3), b = put(7), c = put(60);
  EXPECT_NE(a, b);
  EXPECT_EQ(s.alive(), 3u);
  EXPECT_EQ(s.created(), 3);
  const uint32_t version = s.win(a).version;
  s.release(a);
  EXPECT_EQ(s.win(a).state, kFree);
  EXPECT_EQ(s.win(a).version, version + 1);  // stale queue entries of the slot no longer match
  EXPECT_EQ(s.alive(), 2u);
  EXPECT_NE(put(55), a);  // group 1 does not take group 0's free slot
  EXPECT_EQ(put(10), a);  // group 0 does
  EXPECT_EQ(s.peak_alive(), 4u);
  std::set<int> group0, group1;
  s.for_each_in_group(0, [&](int id, const Win& w) {
    group0.insert(id);
    EXPECT_LT(w.edge, 50);
  });
  s.for_each_in_group(1, [&](int id, const Win& w) {
    group1.insert(id);
    EXPECT_GE(w.edge, 50);
  });
  EXPECT_EQ(group0, (std::set<int>{a, b}));
  EXPECT_EQ(group1.size(), 2u);
  EXPECT_TRUE(group1.count(c));
  EXPECT_EQ(s.pool_bytes(), 4 * sizeof(Win));  // slots handed out: a's was reused
  EXPECT_EQ(s.free_group(0, false), 2 * sizeof(Win));
  EXPECT_EQ(s.free_group(1, false), 2 * sizeof(Win));
}

// Freeing an edge's windows at once is freeing them one by one in the same order: the same free
// list, so the same slots are handed out next, in the same order.
TEST(WindowStore, ReleaseEdgeIsReleaseOneByOne) {
  for (const int groups : {1, 3}) {
    WindowStore one(90, groups), all(90, groups);
    std::vector<uint32_t> ids;
    for (int k = 0; k < 7; ++k) {
      const int e = 40 + k % 2;  // two edges of one group
      for (WindowStore* s : {&one, &all}) {
        const int id = s->alloc(e);
        s->win(id).edge = e;
        s->win(id).state = kDone;
        if (s == &one) ids.push_back(uint32_t(id));
      }
    }
    const std::vector<uint32_t> freed = {ids[4], ids[0], ids[2]};
    for (const uint32_t id : freed) one.release(int(id));
    all.release_edge(40, freed.data(), freed.size());
    EXPECT_EQ(one.alive(), all.alive());
    for (const uint32_t id : freed) {
      EXPECT_EQ(all.win(int(id)).state, kFree);
      EXPECT_EQ(all.win(int(id)).version, one.win(int(id)).version);
    }
    for (int k = 0; k < 4; ++k) EXPECT_EQ(one.alloc(40), all.alloc(40)) << groups << " " << k;
  }
}

TEST(WindowStore, ManySlotsSpanBlocksAndKeepTheirContents) {
  WindowStore s(10, 1);
  std::vector<int> ids;
  for (int k = 0; k < 20000; ++k) {  // more than one block of a small mesh
    const int id = s.alloc(k % 10);
    s.win(id).b0 = k;
    s.win(id).edge = k % 10;
    s.win(id).state = kDone;
    ids.push_back(id);
  }
  EXPECT_EQ(std::set<int>(ids.begin(), ids.end()).size(), ids.size());
  for (int k = 0; k < 20000; ++k) ASSERT_EQ(s.win(ids[k]).b0, k);
  for (int k = 0; k < 20000; ++k) ASSERT_EQ(&s.win(ids[k]), &s.win(0) + ids[k]);  // one range, ids index it
  std::size_t n = 0;
  s.for_each_in_group(0, [&](int, const Win&) { ++n; });
  EXPECT_EQ(n, 20000u);
  s.free_group(0, false);
}

TEST(SlotReservation, CommitsFromItsStartAndWaitsForTheNextPoolWhenSmall) {
  constexpr std::size_t kGiB = std::size_t(1) << 30, kMiB = std::size_t(1) << 20;
  SlotReservation a = SlotReservation::make(kGiB, 4096, false);
  ASSERT_NE(a.base(), nullptr);
  EXPECT_GE(a.reserved(), 4096u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.base()) % (2 * kMiB), 0u);  // huge-page aligned
  a.commit(kMiB);
  EXPECT_GE(a.committed(), kMiB);
  for (std::size_t k = 0; k < kMiB; k += 4096) a.base()[k] = char(k / 4096 + 1);
  char* const base = a.base();
  a.release();
  EXPECT_EQ(a.base(), nullptr);
  SlotReservation b = SlotReservation::make(kGiB, 4096, false);
  if (!kAddressSanitizer) {  // not sanitized: the same pages, still holding what was written
    ASSERT_EQ(b.base(), base);
    EXPECT_GE(b.committed(), kMiB);
    for (std::size_t k = 0; k < kMiB; k += 4096) ASSERT_EQ(b.base()[k], char(k / 4096 + 1));
  }
  b.commit(2 * kMiB);
  b.base()[2 * kMiB - 1] = 7;
  b.discard(0, b.committed());  // pages given back: not cached
  b.release();
  SlotReservation c = SlotReservation::make(kGiB, 4096, true);
  EXPECT_EQ(c.committed(), 0u);
  EXPECT_THROW(c.commit(c.reserved() + 1), std::bad_alloc);
  SlotReservation d = std::move(c);
  EXPECT_EQ(c.base(), nullptr);
  d.commit(4096);
  d.base()[0] = 1;
}

TEST(FieldAssembly, CloseGapsClosesRoundOffGapsOnly) {
  const auto w = [](double b0, double b1) {
    Window x{};
    x.b0 = b0;
    x.b1 = b1;
    return x;
  };
  std::vector<Window> ws = {w(1e-10, 0.3), w(0.3 + 2e-9, 0.6), w(0.7, 1 - 1e-9)};
  close_gaps(ws.data(), ws.size(), 1.0);
  EXPECT_EQ(ws[0].b0, 0);         // gap at the start: closed
  EXPECT_EQ(ws[0].b1, ws[1].b0);  // 2e-9 gap: closed at its middle
  EXPECT_DOUBLE_EQ(ws[0].b1, 0.3 + 1e-9);
  EXPECT_EQ(ws[1].b1, 0.6);  // 0.1 gap: a real gap, kept
  EXPECT_EQ(ws[2].b0, 0.7);
  EXPECT_EQ(ws[2].b1, 1);                                                     // gap at the end: closed
  std::vector<Window> scaled = {w(0, 5), w(5 + 5e-8, 10), w(10 + 5e-7, 20)};  // L = 20: tolerance 2e-7
  close_gaps(scaled.data(), scaled.size(), 20.0);
  EXPECT_EQ(scaled[0].b1, scaled[1].b0);
  EXPECT_LT(scaled[1].b1, scaled[2].b0);
  close_gaps(nullptr, 0, 1.0);  // no windows: nothing to do
}

// distance_on_gap_closed on windows before closing equals distance_on_windows after close_gaps,
// bit for bit, with gaps below, at and above the closing tolerance, at the ends too, and queries
// at the windows' ends and the gaps' middles.
TEST(FieldAssembly, DistanceOnGapClosedIsDistanceOnWindowsAfterCloseGaps) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int queries = 0;
  for (int round = 0; round < 400; ++round) {
    const double L = 0.5 + 3 * u(rng);
    const int n = int(rng() % 9);
    const double tol = kGapClose * L;
    std::vector<Window> ws;
    double x = 0;
    for (int i = 0; i < n; ++i) {
      const int kind = int(rng() % 4);  // no gap, a round-off gap, one at the tolerance, a real gap
      const double gap = kind == 0 ? 0 : kind == 1 ? tol * u(rng) : kind == 2 ? tol : 0.05 * L * u(rng);
      Window w{};
      w.b0 = std::min(L, x + gap);
      w.b1 = std::min(L, w.b0 + L / n * (0.2 + u(rng)));
      if (i + 1 == n && rng() % 2) w.b1 = L - (rng() % 2 ? tol * u(rng) : 0);
      w.sx = L * (2 * u(rng) - 0.5);
      w.sy = L * u(rng);
      w.sigma = u(rng);
      ws.push_back(w);
      x = w.b1;
    }
    std::vector<Window> closed = ws;
    close_gaps(closed.data(), closed.size(), L);
    std::vector<double> at = {0, L, 0.5 * L, L * u(rng)};
    for (std::size_t i = 0; i < ws.size(); ++i)
      for (double v : {ws[i].b0, ws[i].b1, closed[i].b0, closed[i].b1}) at.push_back(v);
    for (std::size_t i = 0; i + 1 < ws.size(); ++i) at.push_back(0.5 * (ws[i].b1 + ws[i + 1].b0));
    const double da = u(rng), db = u(rng);
    for (const double q : at) {
      const double want = distance_on_windows(closed.data(), closed.data() + closed.size(), L, da, db, q);
      const double got = distance_on_gap_closed(
          ws.size(), [&](std::size_t i) { return ws[i].b0; }, [&](std::size_t i) { return ws[i].b1; },
          [&](std::size_t i, double p) { return ws[i].distance_at(p); }, L, da, db, q);
      ASSERT_EQ(got, want) << "round " << round << " x " << q;
      ++queries;
    }
  }
  EXPECT_GT(queries, 4000);
}

TEST(MeshGeometry, ApexesLengthsAndPseudoSourcesOfACube) {
  const Mesh m = make_cube({});
  const Geometry g = build_geometry(m, build_mesh_connectivity(m));
  ASSERT_EQ(g.nv, int(m.n_vertices()));
  ASSERT_EQ(g.ne, int(m.n_edges()));
  for (int h = 0; h < 2 * g.ne; ++h) {
    const auto hh = m.halfedge_handle(h);
    EXPECT_EQ(g.he[h].to, m.to_vertex_handle(hh).idx());
    EXPECT_EQ(g.from(h), m.from_vertex_handle(hh).idx());
    const int e = h >> 1;
    EXPECT_NEAR(g.len[e], m.calc_edge_length(m.edge_handle(e)), 1e-15);
    EXPECT_EQ(g.he[h].next2, m.next_halfedge_handle(m.next_halfedge_handle(hh)).idx());
    if (g.he[h].face < 0) continue;
    // The apex in the edge's canonical frame: its distances to the edge's two ends are the face's
    // other two edge lengths.
    const Vec3 apex = m.point(m.to_vertex_handle(m.next_halfedge_handle(hh)));
    const Vec3 a = m.point(m.vertex_handle(g.from(2 * e))), b = m.point(m.vertex_handle(g.he[2 * e].to));
    EXPECT_NEAR(hyp(g.he[h].apex_x, g.he[h].apex_y), (apex - a).norm(), 1e-12);
    EXPECT_NEAR(hyp(g.he[h].apex_x - g.len[e], g.he[h].apex_y), (apex - b).norm(), 1e-12);
    EXPECT_GE(g.he[h].apex_y, 0);
  }
  // A cube's corners have a total angle below 2π (convex): none is a saddle; the flat vertices
  // inside the faces (total angle 2π) count as pseudo-sources.
  for (int v = 0; v < g.nv; ++v) {
    double angle = 0;
    for (const auto h : m.vih_range(m.vertex_handle(v)))
      if (!m.is_boundary(h)) angle += m.calc_sector_angle(h);  // the corner at to_vertex(h)
    const bool flat_or_saddle = angle > 2 * std::numbers::pi * (1 - 2 * kFlatTol);
    EXPECT_EQ(bool(g.pseudo[v]), flat_or_saddle) << v << " angle " << angle;
  }
  Vec3 lo = m.point(m.vertex_handle(0)), hi = lo;
  for (const auto v : m.vertices()) {
    lo.minimize(m.point(v));
    hi.maximize(m.point(v));
  }
  EXPECT_NEAR(g.diagonal, (hi - lo).norm(), 1e-12);
  EXPECT_GT(median_edge_length(g), 0);
}

TEST(MeshGeometry, BoundaryVerticesArePseudoSources) {
  GridOptions o;
  const Mesh m = make_grid(o);
  const Geometry g = build_geometry(m, build_mesh_connectivity(m));
  for (int v = 0; v < g.nv; ++v) {
    const bool boundary = m.is_boundary(m.vertex_handle(v));
    EXPECT_EQ(bool(g.boundary[v]), boundary);
    for (const auto h : m.voh_range(m.vertex_handle(v))) {  // next2 also along the boundary
      const int next = g.he[h.idx()].next;
      EXPECT_EQ(g.he[h.idx()].next2, next >= 0 ? g.he[next].next : -1);
    }
    if (boundary) {
      EXPECT_TRUE(g.pseudo[v]);
    }
  }
}

}  // namespace
}  // namespace hcut
