// The pipeline without the whole window field (PipelineOptions::keep_field = false: the engine's
// per-edge summaries, geodesic/edge_summary.h) against the pipeline on the whole field: on every
// shared model from sources 0, V/3 and 2V/3, the same green, blue, red and yellow edges (paper rule)
// and the same cut edges of gu2002 and crossing, before and after loop shortening.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "mesh/mesh_io.h"
#include "mesh/topology.h"
#include "pipeline/pipeline.h"
#include "support/shared_models.h"

namespace hcut {
namespace {

void expect_same_method(const MethodResult& a, const MethodResult& b, const std::string& what) {
  EXPECT_EQ(a.cut_before_shortening.in_cut, b.cut_before_shortening.in_cut) << what << ": pruned cut";
  EXPECT_EQ(a.cut.in_cut, b.cut.in_cut) << what << ": final cut";
  EXPECT_EQ(a.length, b.length) << what;
}

TEST(SummaryPipeline, SameClassesAndCutsAsTheWholeField) {
  int models = 0;
  for (const std::string& name : test_support::shared_model_names()) {
    if (!test_support::shared_model_exists(name)) continue;
    const Mesh mesh = load_mesh(test_support::shared_model(name));
    if (compute_topology(mesh).components != 1) continue;  // the pipeline would cut one component only
    ++models;
    const int nv = static_cast<int>(mesh.n_vertices());
    for (const int source : {0, nv / 3, 2 * nv / 3}) {
      const std::string what = name + " from " + std::to_string(source);
      PipelineOptions o;
      o.source = source;
      o.run_gu2002 = o.run_crossing = true;
      o.compute_homology = false;
      o.keep_field = true;
      PipelineResult whole, summary;
      try {
        whole = run_pipeline(mesh, o);
      } catch (const std::exception& e) {
        // A model the pipeline rejects must be rejected the same way without the field.
        o.keep_field = false;
        EXPECT_THROW(run_pipeline(mesh, o), std::exception) << what << ": " << e.what();
        continue;
      }
      o.keep_field = false;
      summary = run_pipeline(mesh, o);
      ASSERT_TRUE(whole.field.windows_kept) << what;
      ASSERT_FALSE(summary.field.windows_kept) << what << ": the pipeline kept the field";
      EXPECT_TRUE(summary.field.windows.empty()) << what;
      EXPECT_EQ(whole.field.vertex_distance, summary.field.vertex_distance) << what;
      const EdgeClasses &a = whole.classes, &b = summary.classes;
      EXPECT_EQ(a.green, b.green) << what << ": green";
      EXPECT_EQ(a.blue, b.blue) << what << ": blue";
      EXPECT_EQ(a.red, b.red) << what << ": red";
      EXPECT_EQ(a.yellow, b.yellow) << what << ": yellow";
      expect_same_method(*whole.gu2002, *summary.gu2002, what + " gu2002");
      expect_same_method(*whole.crossing, *summary.crossing, what + " crossing");
    }
  }
  if (models == 0) GTEST_SKIP() << "shared models folder not found: " << HCUT_SHARED_MODELS_DIR;
}

// The locus rule and the tree methods' exact distances read the windows: the pipeline keeps them.
TEST(SummaryPipeline, KeepsTheFieldWhereTheWindowsAreRead) {
  HCUT_SKIP_WITHOUT_SHARED_MODEL("eight.off");
  const Mesh mesh = load_mesh(test_support::shared_model("eight.off"));
  PipelineOptions o;
  o.compute_homology = false;
  o.classes = ClassRule::Locus;
  EXPECT_TRUE(run_pipeline(mesh, o).field.windows_kept);
  o.classes = ClassRule::Paper;
  o.run_crossing = false;
  o.run_greedy_basis = true;
  o.distances = CutDistances::Exact;
  EXPECT_TRUE(run_pipeline(mesh, o).field.windows_kept);
  o.distances = CutDistances::Graph;
  EXPECT_FALSE(run_pipeline(mesh, o).field.windows_kept);
}

}  // namespace
}  // namespace hcut
