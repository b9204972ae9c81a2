// classify_edges against a direct transcription of NOTES.md's green/blue rules (scanning windows
// with OpenMesh circulators), on shared models and a torus.
#include <gtest/gtest.h>

#include "cut/classify_edges.h"
#include "cut_test_util.h"
#include "geodesic/exact_geodesic.h"
#include "mesh/shapes.h"

namespace hcut {
namespace {

void reference_rules(const Mesh& m, const GeodesicField& f, std::vector<uint8_t>& green, std::vector<uint8_t>& blue) {
  green.assign(m.n_edges(), 0);
  blue.assign(m.n_edges(), 0);
  for (auto eh : m.edges()) {
    if (m.is_boundary(eh)) continue;
    const int f0 = m.face_handle(m.halfedge_handle(eh, 0)).idx(), f1 = m.face_handle(m.halfedge_handle(eh, 1)).idx();
    bool a = false, b = false;
    for (auto w = f.edge_windows_begin(eh.idx()); w != f.edge_windows_end(eh.idx()); ++w) {
      a |= w->face_p == f0;
      b |= w->face_p == f1;
    }
    green[eh.idx()] = a && b;
  }
  for (auto eh : m.edges()) {
    const int e = eh.idx();
    if (m.is_boundary(eh) || green[e]) continue;
    std::set<int> faces;
    for (auto w = f.edge_windows_begin(e); w != f.edge_windows_end(e); ++w)
      if (w->face_p >= 0) faces.insert(w->face_p);
    if (faces.size() != 1) continue;
    const auto h0 = m.halfedge_handle(eh, 0);
    const auto hbar = m.face_handle(h0).idx() == *faces.begin() ? m.halfedge_handle(eh, 1) : h0;
    if (m.face_handle(m.opposite_halfedge_handle(hbar)).idx() != *faces.begin()) continue;
    bool ok = true;
    for (auto h : {m.next_halfedge_handle(hbar), m.prev_halfedge_handle(hbar)}) {
      const int x = m.edge_handle(h).idx();
      if (green[x]) continue;
      for (auto w = f.edge_windows_begin(x); w != f.edge_windows_end(x); ++w)
        if (w->edge_p == e) ok = false;
    }
    blue[e] = ok;
  }
}

void compare(const Mesh& m, int s, const std::string& what) {
  const GeodesicField f = compute_exact_geodesic(m, s);
  const EdgeClasses c = classify_edges(m, f);
  std::vector<uint8_t> g, b;
  reference_rules(m, f, g, b);
  EXPECT_EQ(c.green, g) << what;
  EXPECT_EQ(c.blue, b) << what;
  int ng = 0, nb = 0;
  for (auto x : g) ng += x;
  for (auto x : b) nb += x;
  EXPECT_EQ(c.n_green, ng);
  EXPECT_EQ(c.n_blue, nb);
}

TEST(Classify, MatchesTheRulesAsWritten) {
  compare(make_torus(), 0, "torus");
  HCUT_REQUIRE_MODELS();
  for (const char* name : {"eight.off", "elephant-with-holes.off", "holes.off", "mpi.off"}) {
    const Mesh m = load_mesh(test::model_path(name));
    compare(m, 0, name);
    compare(m, static_cast<int>(m.n_vertices()) / 2, name);
  }
}

}  // namespace
}  // namespace hcut
