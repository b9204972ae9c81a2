// Stress and property run (issue 8 part 4): generated surfaces of genus 0..8 with random noise, other
// triangulations (grid offsets) and random edge flips, cut from many random sources by both
// methods. Every cut must open into a disk, confirmed independently (independent_disk.h); no square
// or circle parameterization may flip a triangle; on the smaller meshes the exact geodesic must
// agree with CGAL's Surface_mesh_shortest_path to 1e-9 of the largest distance.
// The normal run takes about a minute; HCUT_STRESS_LONG=1 runs a much larger one (for the report).
// Counts are printed at the end.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "geodesic/cgal_reference.h"
#include "geodesic/exact_geodesic.h"
#include "mesh/topology.h"
#include "pipeline_checks.h"
#include "stress_meshes.h"

namespace {

using namespace hcut;
using namespace hcut::reliability;

bool long_run() {
  const char* e = std::getenv("HCUT_STRESS_LONG");
  return e && *e && std::string(e) != "0";
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

struct Counts {
  int meshes = 0, sources = 0, cuts_verified = 0, params_verified = 0, cgal_fields = 0;
  double worst_cgal = 0;
  double seconds = 0;
};

TEST(Stress, EveryCutIsAVerifiedDiskAndEveryMapFlipFree) {
  const bool big = long_run();
  // Per genus: meshes (different seeds and resolutions), sources per mesh. Sanitized builds run a
  // smaller version (everything is ~10x slower there).
  const int meshes_per_genus = big ? 6 : kSanitized ? 1 : 3;
  const int sources_per_mesh = big ? 8 : kSanitized ? 2 : 3;
  const int max_genus = 8;
  Counts n;
  const auto t0 = std::chrono::steady_clock::now();
  std::mt19937_64 rng(20261214);
  for (int genus = 0; genus <= max_genus; ++genus) {
    for (int k = 0; k < meshes_per_genus; ++k) {
      StressMeshOptions so;
      so.genus = genus;
      // Resolution per ring diameter (genus 2: 6 ~ 1K faces, 10 ~ 3K); larger in the long run.
      so.resolution = (genus <= 2 ? 8 : 6) + (k % 3) * 2 + (big ? 2 * (k / 3) : 0);
      so.seed = 1 + static_cast<uint64_t>(k) + 100 * static_cast<uint64_t>(genus);
      so.noise = 0.05 + 0.1 * (k % 3);
      so.flip_fraction = k % 2 ? 0.2 : 0.05;
      std::string what;
      const Mesh m = make_stress_mesh(so, &what);
      SCOPED_TRACE(what);
      const Topology t = compute_topology(m);
      ASSERT_EQ(t.genus, genus);
      ASSERT_EQ(t.components, 1);
      ASSERT_TRUE(t.closed());
      ++n.meshes;
      std::uniform_int_distribution<int> pick(0, static_cast<int>(m.n_vertices()) - 1);
      const bool compare_cgal = m.n_faces() <= (big ? 8000u : 4000u);
      std::unique_ptr<hcut::test::CgalMesh> cm;
      if (compare_cgal) cm = std::make_unique<hcut::test::CgalMesh>(hcut::test::to_cgal(m));
      for (int s = 0; s < sources_per_mesh; ++s) {
        PipelineOptions o;
        o.source = pick(rng);
        o.run_gu2002 = o.run_crossing = true;
        o.param_square = o.param_circle = true;
        SCOPED_TRACE("source " + std::to_string(o.source));
        PipelineResult r;
        try {
          r = run_pipeline(m, o);
        } catch (const std::exception& e) {
          ADD_FAILURE() << what << ", source " << o.source << ": run_pipeline threw: " << e.what();
          continue;
        }
        ++n.sources;
        // Every map, square and circle, must be flip-free (the square's convex boundary, 5513b3e).
        const std::string bad = check_result(r, o);
        EXPECT_EQ(bad, "") << what << ", source " << o.source;
        if (!bad.empty()) continue;
        n.cuts_verified += 2, n.params_verified += 4;
        EXPECT_EQ(r.genus, genus);
        // The cut graph of a closed genus-g surface has cycle rank 2g.
        for (const auto* mr : {&*r.gu2002, &*r.crossing}) {
          int cut_vertices = 0;
          std::vector<char> on(r.mesh.n_vertices(), 0);
          for (int e : mr->cut.edges()) {
            const auto h = r.mesh.halfedge_handle(r.mesh.edge_handle(e), 0);
            for (auto v : {r.mesh.from_vertex_handle(h), r.mesh.to_vertex_handle(h)})
              if (!on[v.idx()]) on[v.idx()] = 1, ++cut_vertices;
          }
          if (genus > 0) {
            EXPECT_EQ(static_cast<int>(mr->cut.edge_count()) - cut_vertices + 1, 2 * genus) << what;
          }
        }
        if (compare_cgal && s < 2) {
          const std::vector<double> ref = hcut::test::cgal_vertex_distances(*cm, o.source);
          double dmax = 0, err = 0;
          for (double d : ref) dmax = std::max(dmax, d);
          // r.mesh is the (only) component with the same vertex order (input_vertex is the identity).
          for (std::size_t v = 0; v < ref.size(); ++v)
            err = std::max(err, std::fabs(r.field.vertex_distance[v] - ref[r.input_vertex[v]]));
          EXPECT_LE(err, 1e-9 * dmax) << what << ", source " << o.source;
          n.worst_cgal = std::max(n.worst_cgal, err / dmax);
          ++n.cgal_fields;
        }
      }
    }
  }
  n.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[stress] %s run: %d meshes (genus 0..%d), %d sources, %d cuts verified (both methods), %d "
      "parameterizations flip-free (square and circle), %d geodesic fields vs CGAL (worst %.3g of max "
      "distance), %.1f s\n",
      big ? "long" : "normal", n.meshes, max_genus, n.sources, n.cuts_verified, n.params_verified, n.cgal_fields,
      n.worst_cgal, n.seconds);
}

// The reference cuts (tree-cotree, greedy-basis with graph and exact distances) on noisy, flipped
// stress meshes of genus 1..6: verified disks, flip-free maps, cycle rank 2g, 2g greedy loops.
TEST(Stress, TreeCutsAreVerifiedDisksWithTwoGLoops) {
  std::mt19937_64 rng(20261217);
  int cuts = 0;
  for (int genus = 1; genus <= 6; ++genus) {
    StressMeshOptions so;
    so.genus = genus;
    so.resolution = genus <= 2 ? 8 : 6;
    so.seed = 7 + static_cast<uint64_t>(genus);
    so.noise = 0.15;
    so.flip_fraction = 0.2;
    std::string what;
    const Mesh m = make_stress_mesh(so, &what);
    std::uniform_int_distribution<int> pick(0, static_cast<int>(m.n_vertices()) - 1);
    for (const CutDistances distances : {CutDistances::Graph, CutDistances::Exact}) {
      PipelineOptions o;
      o.source = pick(rng);
      o.run_crossing = false;
      o.run_tree_cotree = o.run_greedy_basis = true;
      o.distances = distances;
      o.tree_cotree_breadth_first = distances == CutDistances::Graph;  // both trees of tree-cotree get a run
      o.param_square = true;
      o.compute_homology = false;
      const std::string where = what + ", source " + std::to_string(o.source) +
                                (distances == CutDistances::Exact ? ", exact distances" : ", graph distances");
      PipelineResult r;
      try {
        r = run_pipeline(m, o);
      } catch (const std::exception& e) {
        ADD_FAILURE() << where << ": run_pipeline threw: " << e.what();
        continue;
      }
      EXPECT_EQ(check_result(r, o), "") << where;
      EXPECT_EQ(r.greedy_basis->loops.size(), static_cast<std::size_t>(2 * genus)) << where;
      EXPECT_TRUE(r.tree_cotree->loops.empty()) << where;
      for (const auto* mr : {&*r.tree_cotree, &*r.greedy_basis}) {
        int cut_vertices = 0;
        std::vector<char> on(r.mesh.n_vertices(), 0);
        for (int e : mr->cut.edges()) {
          const auto h = r.mesh.halfedge_handle(r.mesh.edge_handle(e), 0);
          for (auto v : {r.mesh.from_vertex_handle(h), r.mesh.to_vertex_handle(h)})
            if (!on[v.idx()]) on[v.idx()] = 1, ++cut_vertices;
        }
        EXPECT_EQ(static_cast<int>(mr->cut.edge_count()) - cut_vertices + 1, 2 * genus) << where;
        ++cuts;
      }
    }
  }
  std::printf("[stress] reference cuts: %d verified (tree-cotree, greedy-basis; graph and exact distances)\n", cuts);
}

}  // namespace
