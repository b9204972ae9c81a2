// Invariant checks on a GeodesicField shared by the geodesic tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "geodesic/geodesic_field.h"
#include "mesh/genus_surface.h"
#include "mesh/mesh.h"
#include "mesh/progress.h"

namespace hcut::test {

// Windows of every reached edge partition [0, L] (sorted, no gap or overlap beyond round-off), and
// f_p / e_p are consistent with the mesh: f_p is one of e's faces or -1, e_p is an edge of f_p other
// than e (or -1), radial windows (f_p = -1) start at an endpoint with sy = 0.
// Two fields are the same bit for bit: vertex distances and every window with all its data.
inline void expect_identical_fields(const GeodesicField& a, const GeodesicField& b) {
  EXPECT_EQ(a.vertex_distance, b.vertex_distance);
  EXPECT_EQ(a.edge_begin, b.edge_begin);
  ASSERT_EQ(a.windows.size(), b.windows.size());
  for (std::size_t i = 0; i < a.windows.size(); ++i) {
    const Window &x = a.windows[i], &y = b.windows[i];
    EXPECT_TRUE(x.b0 == y.b0 && x.b1 == y.b1 && x.sx == y.sx && x.sy == y.sy && x.sigma == y.sigma &&
                x.face_p == y.face_p && x.edge_p == y.edge_p && x.source_vertex == y.source_vertex &&
                x.pseudo_source == y.pseudo_source)
        << "window " << i;
  }
}

inline void expect_field_invariants(const Mesh& mesh, const GeodesicField& f, const std::string& what) {
  ASSERT_EQ(f.n_edges(), mesh.n_edges());
  int bad_cover = 0, bad_fp = 0, bad_ep = 0;
  std::string first_bad;
  auto describe = [&](int e) {
    std::string d = "edge " + std::to_string(e) + " L=" + std::to_string(f.edge_length[e]) + ":";
    for (const Window* w = f.edge_windows_begin(e); w != f.edge_windows_end(e); ++w) {
      char b[96];
      std::snprintf(b, sizeof b, " [%.17g, %.17g]", w->b0, w->b1);
      d += b;
    }
    return d;
  };
  for (const auto eh : mesh.edges()) {
    const int e = eh.idx();
    const double L = f.edge_length[e];
    const auto h0 = mesh.halfedge_handle(eh, 0), h1 = mesh.halfedge_handle(eh, 1);
    const int fa = mesh.face_handle(h0).idx(), fb = mesh.face_handle(h1).idx();
    const bool reached = std::isfinite(f.vertex_distance[mesh.from_vertex_handle(h0).idx()]);
    const std::size_t n = f.edge_window_count(e);
    if (L <= 0) continue;
    if (!reached || !f.complete) continue;
    const double tol = 1e-9 * L;
    if (n == 0) {
      if (first_bad.empty()) first_bad = describe(e);
      ++bad_cover;
      continue;
    }
    const Window* w = f.edge_windows_begin(e);
    bool bad = std::fabs(w[0].b0) > tol || std::fabs(w[n - 1].b1 - L) > tol;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(w[i].b1 > w[i].b0) || w[i].sy < 0) bad = true;
      if (i + 1 < n && std::fabs(w[i + 1].b0 - w[i].b1) > tol) bad = true;
      if (w[i].face_p != -1 && w[i].face_p != fa && w[i].face_p != fb) ++bad_fp;
      if (w[i].face_p == -1 && (w[i].sy != 0 || w[i].source_vertex < 0)) ++bad_fp;
      if (w[i].edge_p != -1) {
        bool ok = w[i].edge_p != e && w[i].face_p >= 0;
        if (ok) {
          bool in_face = false;
          for (const auto fe : mesh.fe_range(mesh.face_handle(w[i].face_p))) in_face |= fe.idx() == w[i].edge_p;
          ok = in_face;
        }
        if (!ok) ++bad_ep;
      }
    }
    if (bad && first_bad.empty()) first_bad = describe(e);
    bad_cover += bad;
  }
  EXPECT_EQ(bad_cover, 0) << what << ": edges whose windows do not partition [0, L], first: " << first_bad;
  EXPECT_EQ(bad_fp, 0) << what << ": windows with a wrong f_p";
  EXPECT_EQ(bad_ep, 0) << what << ": windows with a wrong e_p";
}

// An engine's run(mesh, options) with options.progress set (Options: its options struct) throws
// hcut::Cancelled on a genus-2 surface when the token is cancelled before the call, and when the
// progress callback cancels it on its second report, promptly (at most one report more).
template <class Options, class Run>
void expect_cancel_throws_promptly(const Run& run) {
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 30;
  const Mesh m = make_genus_surface(go).mesh;
  CancelToken token;
  token.cancel();
  Options o;
  o.progress.cancel = &token;
  EXPECT_THROW(run(m, o), Cancelled);
  // Cancelled from the progress callback in the middle of the run.
  CancelToken later;
  int calls = 0;
  Options o2;
  o2.progress.cancel = &later;
  o2.progress.callback = [&](std::string_view, double) {
    if (++calls == 2) later.cancel();
  };
  EXPECT_THROW(run(m, o2), Cancelled);
  EXPECT_LE(calls, 3);
}

}  // namespace hcut::test
