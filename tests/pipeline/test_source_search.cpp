// The automatic source (source_search.h) and cut augmentation (cut_augmentation.h) on generated
// meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "cut/cut_open.h"
#include "mesh/shapes.h"
#include "param/sliding_boundary.h"
#include "pipeline/cut_augmentation.h"
#include "pipeline/source_search.h"

namespace hcut {
namespace {

Mesh torus() {
  TorusOptions o;
  o.n = 30, o.m = 12;
  return make_torus(o);
}

TEST(SourceSearch, FarthestPointCandidatesAndTheBestPerMethodWhateverTheJobs) {
  const Mesh t = torus();
  SourceSearchOptions so;
  so.candidates = 5;
  so.pipeline.run_gu2002 = so.pipeline.run_crossing = true;
  const SourceSearchResult a = search_source(t, so);
  ASSERT_EQ(a.candidates.size(), 5u);
  ASSERT_EQ(a.methods.size(), 2u);
  EXPECT_EQ(a.candidates[0].source, 0);
  std::set<int> distinct;
  for (const auto& c : a.candidates) {
    distinct.insert(c.source);
    EXPECT_TRUE(c.error.empty()) << c.error;
    ASSERT_EQ(c.l2.size(), 2u);
  }
  EXPECT_EQ(distinct.size(), 5u);
  for (std::size_t k = 0; k < 2; ++k)
    for (const auto& c : a.candidates) EXPECT_LE(a.candidates[a.best[k]].l2[k], c.l2[k]);
  // each candidate's figure is that of run_pipeline from it
  PipelineOptions po = so.pipeline;
  po.source = a.candidates[2].source;
  po.param_square = true;
  EXPECT_EQ(run_pipeline(t, po).crossing->square->stretch.l2, a.candidates[2].l2[1]);
  so.jobs = 3;
  const SourceSearchResult b = search_source(t, so);
  for (std::size_t c = 0; c < a.candidates.size(); ++c) {
    EXPECT_EQ(b.candidates[c].source, a.candidates[c].source);
    EXPECT_EQ(b.candidates[c].l2, a.candidates[c].l2);
  }
  EXPECT_EQ(b.best, a.best);
  so.candidates = 0;
  EXPECT_THROW(search_source(t, so), std::invalid_argument);
}

TEST(CutAugmentation, KeepsOnlyPathsThatLowerTheStretchAndEveryCutIsADisk) {
  const Mesh t = torus();
  PipelineOptions po;
  po.param_square = true;
  po.augment = true;
  po.augment_max_steps = 6;
  const PipelineResult r = run_pipeline(t, po);
  const MethodResult& m = *r.crossing;
  ASSERT_TRUE(m.augmented);
  ASSERT_EQ(m.augment_l2.size(), static_cast<std::size_t>(m.augment_steps + 1));
  EXPECT_GE(m.augment_tries, m.augment_steps);
  for (int s = 1; s <= m.augment_steps; ++s) EXPECT_LT(m.augment_l2[s], m.augment_l2[s - 1]);
  EXPECT_EQ(m.square->stretch.l2, m.augment_l2[m.augment_steps]);
  EXPECT_TRUE(check_disk(m.disk.mesh).is_disk());
  EXPECT_GE(m.length, m.length_before_augment);
  // without augmentation, the same cut as the first entry
  PipelineOptions plain = po;
  plain.augment = false;
  EXPECT_EQ(run_pipeline(t, plain).crossing->square->stretch.l2, m.augment_l2[0]);
  // with the optimized boundary: the steps are scored on its maps with the descent cut short (the
  // first is that map of the cut without augmentation), each lowers it; the kept cut is then mapped
  // in full, at most the last step's L2, a lower L2 than the arc boundary's
  PipelineOptions optimized = po;
  optimized.boundary = BoundaryPlacement::Optimized;
  const PipelineResult ro = run_pipeline(t, optimized);
  const MethodResult& mo = *ro.crossing;
  ASSERT_EQ(mo.augment_l2.size(), static_cast<std::size_t>(mo.augment_steps + 1));
  for (int s = 1; s <= mo.augment_steps; ++s) EXPECT_LT(mo.augment_l2[s], mo.augment_l2[s - 1]);
  EXPECT_LE(mo.square->stretch.l2, mo.augment_l2.back());
  optimized.augment = false;
  const PipelineResult unaugmented = run_pipeline(t, optimized);
  const DiskMesh& plain_disk = unaugmented.crossing->disk;
  const CutAugmentationOptions defaults;
  SlidingBoundaryOptions scoring;
  scoring.descent_iterations = defaults.scoring_descent_iterations;
  scoring.polish_sweeps = defaults.scoring_polish_sweeps;
  EXPECT_EQ(parameterize_sliding_boundary(plain_disk.mesh, plain_disk.boundary_loop, plain_disk.input_vertex, scoring)
                .stretch.l2,
            mo.augment_l2[0]);
  EXPECT_LT(mo.square->stretch.l2, m.square->stretch.l2);
  EXPECT_EQ(mo.square->stretch.flipped, 0);
  EXPECT_TRUE(check_disk(mo.disk.mesh).is_disk());
  // it needs a map to measure with
  plain.augment = true;
  plain.param_square = false;
  EXPECT_THROW(run_pipeline(t, plain), std::invalid_argument);
}

// Scoring maps without any descent differ from the full maps: the steps are measured on them, and
// the kept cut gets its full map (the lower of the two).
TEST(CutAugmentation, ScoresOnTheCutShortMapAndMapsTheKeptCutInFull) {
  const Mesh t = torus();
  PipelineOptions po;
  po.param_square = true;
  const PipelineResult unaugmented = run_pipeline(t, po);
  const MethodResult& plain = *unaugmented.crossing;
  CutAugmentationOptions ao;
  ao.param.boundary = BoundaryPlacement::Optimized;
  ao.max_steps = 3;
  ao.scoring_descent_iterations = 0;
  ao.scoring_polish_sweeps = 0;
  const CutAugmentationResult a = augment_cut_until_stretch_stops_falling(t, plain.cut, ao);
  SlidingBoundaryOptions none;
  none.descent_iterations = 0;
  none.polish_sweeps = 0;
  const ParamResult reweighted_only =
      parameterize_sliding_boundary(plain.disk.mesh, plain.disk.boundary_loop, plain.disk.input_vertex, none);
  EXPECT_EQ(a.l2_per_step[0], reweighted_only.stretch.l2);
  ASSERT_EQ(a.l2_per_step.size(), static_cast<std::size_t>(a.steps + 1));
  const ParamResult full =
      parameterize_stretch_minimizing(a.disk.mesh, a.disk.boundary_loop, a.disk.input_vertex, ao.param);
  EXPECT_EQ(a.param.stretch.l2, std::min(full.stretch.l2, a.l2_per_step.back()));
  EXPECT_LT(a.param.stretch.l2, a.l2_per_step.back()) << "the full descent lowers the scoring map's L2";
  EXPECT_GT(a.param.descent_iterations, 0);
  EXPECT_EQ(a.param.stretch.flipped, 0);
  EXPECT_TRUE(check_disk(a.disk.mesh).is_disk());
  ao.scoring_polish_sweeps = -1;
  EXPECT_THROW(augment_cut_until_stretch_stops_falling(t, plain.cut, ao), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
