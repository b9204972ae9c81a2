// The exact geodesic's memory budget (ExactGeodesicOptions::memory_budget): a budget too small for
// the propagation stops it with MemoryBudgetError; one that holds the propagation but not the whole
// field stops the field's assembly, while the same budget without the field (keep_field = false)
// gives the same distances; the automatic budget is a fraction of the physical memory.
#include <gtest/gtest.h>

#include <unistd.h>

#include "geodesic/exact_geodesic.h"
#include "geodesic/memory_budget.h"
#include "test_meshes.h"

namespace hcut::test {
namespace {

Mesh knot_or_torus() {
  const auto path = shared_models_dir() / "knot.off";
  if (std::filesystem::exists(path)) return load_mesh(path.string());
  TorusOptions to;  // under 8,192 edges, like the knot: pool blocks of 2^12 windows
  to.n = 60;
  to.m = 30;
  return make_torus(to);
}

TEST(MemoryBudget, ATinyBudgetStopsThePropagationWithTheFigures) {
  const Mesh mesh = knot_or_torus();
  ExactGeodesicOptions o;
  o.memory_budget = 50'000;
  try {
    compute_exact_geodesic(mesh, 0, o);
    FAIL() << "a 50 KB budget was not enforced";
  } catch (const MemoryBudgetError& e) {
    EXPECT_EQ(e.budget_bytes, 50'000u);
    EXPECT_GT(e.needed_bytes, e.budget_bytes);
    EXPECT_NE(std::string(e.what()).find("the geodesic needs more than"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("budget 0.0477 MB"), std::string::npos) << e.what();
  }
  // An InputError for the callers that map bad input to exit 1.
  EXPECT_THROW(compute_exact_geodesic(mesh, 0, o), InputError);
}

TEST(MemoryBudget, ABudgetForThePropagationButNotTheFieldStopsTheAssemblyOnly) {
  const Mesh mesh = knot_or_torus();
  ExactGeodesicStats st;
  const GeodesicField whole = compute_exact_geodesic(mesh, 0, {}, &st);
  // The windows of the whole field, in bytes, must be more than one pool block (192 KB on a mesh
  // this size) for the test to tell the two checks apart.
  ASSERT_GT(whole.windows.size() * sizeof(Window), std::size_t(400'000));
  ExactGeodesicOptions o;
  // Each new block is checked against the slots used, the block and the arrays, all within the
  // propagation's peak: this budget admits every block.
  o.memory_budget = st.peak_bytes + (std::size_t(48) << 12);
  EXPECT_LT(o.memory_budget, st.total_peak_bytes);
  EXPECT_THROW(compute_exact_geodesic(mesh, 0, o), MemoryBudgetError);
  o.keep_field = false;
  ExactGeodesicStats summary_stats;
  const GeodesicField summary = compute_exact_geodesic(mesh, 0, o, &summary_stats);
  EXPECT_LE(summary_stats.peak_bytes, o.memory_budget);
  EXPECT_EQ(summary.vertex_distance, whole.vertex_distance);
  // A budget above the whole computation's peak changes nothing.
  o.keep_field = true;
  o.memory_budget = st.total_peak_bytes + (std::size_t(1) << 20);
  EXPECT_EQ(compute_exact_geodesic(mesh, 0, o).vertex_distance, whole.vertex_distance);
}

TEST(MemoryBudget, AutomaticIsThreeQuartersOfThePhysicalMemory) {
  const std::size_t physical = std::size_t(::sysconf(_SC_PHYS_PAGES)) * std::size_t(::sysconf(_SC_PAGESIZE));
  const std::size_t automatic = resolve_memory_budget(0);
  EXPECT_GT(automatic, physical / 4 * 3 - (std::size_t(1) << 20));
  EXPECT_LE(automatic, physical / 4 * 3);
  EXPECT_EQ(resolve_memory_budget(12345), 12345u);
}

}  // namespace
}  // namespace hcut::test
