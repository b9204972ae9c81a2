// The viewer's suggest-v_s and geometry-image jobs, GL-free: what they hand to the GL thread (the
// candidate table and markers, the images' pixels) and how they reject what they cannot do.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "mesh/errors.h"
#include "mesh/shapes.h"
#include "viewer/job.h"

using namespace hcut;
using namespace hcut::view;

namespace {
// A small torus with its field, both methods and square maps, as the viewer's compute job makes it.
std::shared_ptr<const SceneData> torus_scene() {
  ComputeRequest r;
  r.model = make_model_data("torus", make_torus(TorusOptions{24, 12, 1.0, 0.4}), {});
  r.source = 0;
  r.param_circle = false;
  return run_compute(r, Progress{}, [](std::shared_ptr<const SceneData>) {});
}
}  // namespace

TEST(ViewerJobs, SuggestSourceListsTheCandidatesWithTheirPositions) {
  const auto scene = torus_scene();
  SourceSearchRequest r;
  r.scene = scene;
  r.candidates = 3;
  const auto out = run_source_search(r, Progress{});
  ASSERT_TRUE(out->source_search);
  const SourceSearchDisplay& s = *out->source_search;
  ASSERT_EQ(s.result.candidates.size(), 3u);
  ASSERT_EQ(s.candidate_position.size(), 3u);
  ASSERT_EQ(s.result.methods.size(), 2u);
  for (std::size_t i = 0; i < 3; ++i) {
    const SourceCandidate& c = s.result.candidates[i];
    EXPECT_EQ(s.candidate_position[i], scene->model->vertex_position[c.source]);
    ASSERT_EQ(c.l2.size(), 2u);
    for (double l2 : c.l2) EXPECT_GE(l2, 1.0);  // normalized L2 stretch is at least 1
  }
  // The best per method is the candidate of lowest L2.
  ASSERT_EQ(s.result.best.size(), 2u);
  for (int m = 0; m < 2; ++m)
    for (const SourceCandidate& c : s.result.candidates)
      EXPECT_LE(s.result.candidates[s.result.best[m]].l2[m], c.l2[m]);
  // The rest of the scene is the one it was asked about.
  EXPECT_EQ(out->model, scene->model);
  EXPECT_EQ(out->field, scene->field);
  EXPECT_EQ(out->result, scene->result);
}

TEST(ViewerJobs, GeometryImagesOfBothMethodsSpanTheirBox) {
  const auto scene = torus_scene();
  GeometryImageRequest r;
  r.scene = scene;
  r.size = 65;
  const auto out = run_geometry_image(r, Progress{});
  ASSERT_TRUE(out->geometry_image);
  const GeometryImageDisplay& g = *out->geometry_image;
  EXPECT_EQ(g.size, 65);
  for (int slot = 0; slot < 2; ++slot) {
    ASSERT_EQ(g.rgb[slot].size(), 65u * 65u * 3u);
    // Positions are normalized to the samples' box: every channel reaches 0 and 255.
    for (int k = 0; k < 3; ++k) {
      uint8_t lo = 255, hi = 0;
      for (std::size_t i = k; i < g.rgb[slot].size(); i += 3)
        lo = std::min(lo, g.rgb[slot][i]), hi = std::max(hi, g.rgb[slot][i]);
      EXPECT_EQ(lo, 0) << "slot " << slot << " channel " << k;
      EXPECT_EQ(hi, 255) << "slot " << slot << " channel " << k;
    }
  }
}

TEST(ViewerJobs, GeometryImageRejectsABadSizeAndAMissingCut) {
  const auto scene = torus_scene();
  GeometryImageRequest r;
  r.scene = scene;
  r.size = 100;
  EXPECT_THROW(run_geometry_image(r, Progress{}), std::invalid_argument);
  auto no_cut = std::make_shared<SceneData>(*scene);
  no_cut->result.reset();
  r.scene = no_cut;
  r.size = 65;
  EXPECT_THROW(run_geometry_image(r, Progress{}), InputError);
  SourceSearchRequest s;
  EXPECT_THROW(run_source_search(s, Progress{}), InputError);  // no model
}
