// The viewer's suggest-v_s and geometry-image jobs, GL-free: what they hand to the GL thread (the
// candidate table and markers, the images' pixels) and how they reject what they cannot do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <stdexcept>

#include "geodesic/isolines.h"
#include "mesh/errors.h"
#include "mesh/shapes.h"
#include "pipeline/geometry_image_search.h"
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

// The window shows what `hcut gim` writes: the same search on the scene's cut, the kept cut named.
TEST(ViewerJobs, GeometryImageIsTheSearchOfHcutGim) {
  const auto scene = torus_scene();
  GeometryImageRequest r;
  r.scene = scene;
  r.size = 65;
  const auto out = run_geometry_image(r, Progress{});
  const GeometryImageDisplay& g = *out->geometry_image;
  for (int slot = 0; slot < 2; ++slot) {
    GeometryImageSearchOptions o;
    o.image.size = 65;
    const GeometryImageSearchResult s = search_geometry_image(*scene->result, r.methods[slot], o);
    EXPECT_EQ(g.fraction[slot], s.candidates[s.kept].fraction) << slot;
    EXPECT_EQ(g.candidates[slot], static_cast<int>(s.candidates.size())) << slot;
    EXPECT_EQ(g.mated[slot], s.mated.mated) << slot;
    EXPECT_NE(g.cut[slot].find(s.candidates[s.kept].paths == 0 ? "shortened" : s.candidates[s.kept].cut),
              std::string::npos)
        << g.cut[slot];
    EXPECT_GT(g.fraction[slot], 0.0);
    EXPECT_LT(g.fraction[slot], 0.05);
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

// The compute job's stages as the GL thread receives them (a fake publish records each).
namespace {
struct Stage {
  bool has_field = false, approximate = false, has_result = false;
  std::vector<float> vertex_distance;
};
std::vector<Stage> compute_stages(ComputeRequest r, std::shared_ptr<const SceneData>* final_scene) {
  std::vector<Stage> stages;
  auto record = [&](const std::shared_ptr<const SceneData>& s) {
    Stage st;
    st.has_field = s->field != nullptr;
    st.approximate = s->field && s->field->approximate;
    st.has_result = s->result != nullptr;
    if (s->field) st.vertex_distance = s->field->vertex_distance;
    stages.push_back(std::move(st));
  };
  auto out = run_compute(r, Progress{}, record);
  record(out);
  if (final_scene) *final_scene = out;
  return stages;
}
// A torus big enough that merging windows changes distances (by less than the tolerance).
ComputeRequest torus_request() {
  ComputeRequest r;
  r.model = make_model_data("torus", make_torus(TorusOptions{48, 24, 1.0, 0.4}), {});
  r.source = 3;
  r.param_circle = false;
  return r;
}
}  // namespace

TEST(ViewerJobs, ComputePublishesTheApproximateFieldBeforeTheExactOne) {
  ComputeRequest r = torus_request();
  std::shared_ptr<const SceneData> scene;
  const auto stages = compute_stages(r, &scene);
  // approximate field, exact field, exact field with the cuts.
  ASSERT_EQ(stages.size(), 3u);
  EXPECT_TRUE(stages[0].has_field && stages[0].approximate && !stages[0].has_result);
  EXPECT_TRUE(stages[1].has_field && !stages[1].approximate && !stages[1].has_result);
  EXPECT_TRUE(stages[2].has_field && !stages[2].approximate && stages[2].has_result);
  // The first isolines are close to the exact ones, and not the same numbers.
  ASSERT_EQ(stages[0].vertex_distance.size(), stages[1].vertex_distance.size());
  const float maxd = *std::max_element(stages[1].vertex_distance.begin(), stages[1].vertex_distance.end());
  double worst = 0;
  for (std::size_t v = 0; v < stages[0].vertex_distance.size(); ++v)
    worst = std::max(worst, double(std::fabs(stages[0].vertex_distance[v] - stages[1].vertex_distance[v])));
  EXPECT_LT(worst, 0.01 * maxd);
  EXPECT_GT(worst, 0.0);
  // The viewer's field keeps no windows where the pipeline does not read them; the hover's count
  // comes from the summaries and equals the whole field's count.
  ASSERT_TRUE(scene->result);
  EXPECT_FALSE(scene->result->field.windows_kept);
  EXPECT_GT(scene->field->windows, 0u);

  // Without the progressive stage: the exact field first.
  r.progressive = 0;
  const auto plain = compute_stages(r, nullptr);
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_FALSE(plain[0].approximate);
  EXPECT_EQ(plain[0].vertex_distance, stages[1].vertex_distance);
}

TEST(ViewerJobs, FastApproximateRunsTheWholePipelineOnTheApproximateField) {
  ComputeRequest r = torus_request();
  r.approximate = 1e-3;
  std::shared_ptr<const SceneData> scene;
  const auto stages = compute_stages(r, &scene);
  ASSERT_EQ(stages.size(), 2u);  // no exact stage at all
  for (const Stage& s : stages) EXPECT_TRUE(s.has_field && s.approximate);
  ASSERT_TRUE(scene->result && scene->crossing && scene->gu2002);
  EXPECT_GT(scene->result->field.merge_tolerance, 0);
  EXPECT_TRUE(scene->result->field_reused);
}

TEST(ViewerJobs, TheLocusRuleKeepsTheWindows) {
  ComputeRequest r = torus_request();
  r.classes = ClassRule::Locus;
  r.progressive = 0;
  std::shared_ptr<const SceneData> scene;
  compute_stages(r, &scene);
  ASSERT_TRUE(scene->result);
  EXPECT_TRUE(scene->result->field.windows_kept);
  EXPECT_TRUE(scene->result->field_reused);
}

// The exact isolines: gathered while the exact field propagates (no windows kept), on the exact
// field's own range, equal (as floats) to geodesic_isolines on the whole field; none on the
// approximate field; a new count through run_isolines gives that count's.
namespace {
std::vector<glm::vec3> whole_field_segments(const ModelData& m, int source, double range, int count) {
  const GeodesicField f = compute_exact_geodesic(m.mesh, source);
  std::vector<glm::vec3> out;
  for (const double v : isoline_values(range, count))
    for (const auto& line : geodesic_isolines(m.mesh, f, v))
      for (std::size_t i = 0; i + 1 < line.size(); ++i)
        for (const Vec3& p : {line[i], line[i + 1]}) out.emplace_back(float(p[0]), float(p[1]), float(p[2]));
  return out;
}
}  // namespace

// The exact isolines in a UV map (isoline_uv_segments): each segment's barycentric ends over its
// face's corners give its 3D ends, and through the corners' UVs its ends in the map, where
// consecutive segments of an isoline meet, except where it crosses the cut: there the two copies
// of the crossing both lie on the map's boundary.
TEST(ViewerJobs, ExactIsolinesInTheUvMap) {
  ComputeRequest r = torus_request();
  r.isolines = 12;
  const auto out = run_compute(r, Progress{}, [](std::shared_ptr<const SceneData>) {});
  ASSERT_TRUE(out->isolines && out->crossing && out->crossing->square);
  const IsolineDisplay& d = *out->isolines;
  const ParamDisplay& p = *out->crossing->square;
  const ModelData& m = *out->model;
  const std::size_t n = d.segment_face.size();
  ASSERT_EQ(2 * n, d.segments.size());
  ASSERT_EQ(2 * n, d.segment_bary.size());
  float worst3d = 0;
  for (std::size_t i = 0; i < 2 * n; ++i) {
    const int f = d.segment_face[i / 2];
    const glm::vec3& b = d.segment_bary[i];
    const glm::vec3 q =
        b[0] * m.corner_position[3 * f] + b[1] * m.corner_position[3 * f + 1] + b[2] * m.corner_position[3 * f + 2];
    worst3d = std::max(worst3d, glm::length(q - d.segments[i]));
  }
  EXPECT_LT(worst3d, 1e-5f);
  const std::vector<glm::vec2> uv = isoline_uv_segments(d, p.corner_uv);
  ASSERT_EQ(uv.size(), 2 * n);
  auto to_boundary = [&](const glm::vec2& x) {
    float best = 1e30f;
    for (std::size_t k = 0; k + 1 < p.boundary_segments.size(); k += 2) {
      const glm::vec2 a = p.boundary_segments[k], ab = p.boundary_segments[k + 1] - a;
      const float t = std::clamp(glm::dot(x - a, ab) / std::max(glm::dot(ab, ab), 1e-30f), 0.0f, 1.0f);
      best = std::min(best, glm::length(x - (a + t * ab)));
    }
    return best;
  };
  int chained = 0, breaks = 0, stray = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (d.segments[2 * i + 1] != d.segments[2 * i + 2]) continue;  // not consecutive on one isoline
    ++chained;
    if (glm::length(uv[2 * i + 1] - uv[2 * i + 2]) < 1e-5f) continue;
    ++breaks;
    if (to_boundary(uv[2 * i + 1]) > 1e-5f || to_boundary(uv[2 * i + 2]) > 1e-5f) ++stray;
  }
  EXPECT_GT(chained, 500);
  EXPECT_GT(breaks, 0);  // the isolines around the torus cross its cut
  EXPECT_LT(breaks, chained / 10);
  EXPECT_EQ(stray, 0) << "of " << breaks << " breaks in the map";
  for (const glm::vec2& x : uv) {
    EXPECT_GE(x.x, p.uv_lo.x - 1e-5f);
    EXPECT_LE(x.x, p.uv_hi.x + 1e-5f);
    EXPECT_GE(x.y, p.uv_lo.y - 1e-5f);
    EXPECT_LE(x.y, p.uv_hi.y + 1e-5f);
  }
}

TEST(ViewerJobs, ExactIsolinesComeWithTheExactField) {
  ComputeRequest r = torus_request();
  r.run_methods = false;
  r.isolines = 12;
  std::vector<std::shared_ptr<const SceneData>> stages;
  const auto out = run_compute(r, Progress{}, [&](std::shared_ptr<const SceneData> s) { stages.push_back(s); });
  ASSERT_EQ(stages.size(), 1u);
  ASSERT_TRUE(stages[0]->field && stages[0]->field->approximate);
  EXPECT_FALSE(stages[0]->isolines);  // the shader's stand in
  ASSERT_TRUE(out->isolines && out->field && !out->field->approximate);
  const IsolineDisplay& d = *out->isolines;
  EXPECT_EQ(d.source, 3);
  EXPECT_EQ(d.count, 12);
  EXPECT_DOUBLE_EQ(d.range, out->field->max_distance);  // the exact field's own range
  EXPECT_NE(d.range, stages[0]->field->max_distance);
  ASSERT_GT(d.segments.size(), 100u);
  EXPECT_EQ(d.segments, whole_field_segments(*out->model, 3, d.range, 12));

  IsolineRequest again;
  again.scene = out;
  again.count = 5;
  again.range = d.range;
  const auto five = run_isolines(again, Progress{});
  ASSERT_TRUE(five->isolines);
  EXPECT_EQ(five->field, out->field);
  EXPECT_EQ(five->isolines->count, 5);
  EXPECT_EQ(five->isolines->segments, whole_field_segments(*out->model, 3, d.range, 5));
  again.range = 0;
  EXPECT_THROW(run_isolines(again, Progress{}), InputError);

  r.approximate = 1e-3;
  const auto approx = run_compute(r, Progress{}, [](std::shared_ptr<const SceneData>) {});
  EXPECT_FALSE(approx->isolines);
  again.scene = approx;
  again.range = 1;
  EXPECT_THROW(run_isolines(again, Progress{}), InputError);
}
