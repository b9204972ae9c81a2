// Screen layout (sidebar, view grid, captions, colour bar), Fit at 80%, cut segments, the shared
// stretch scale.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mesh/shapes.h"
#include "viewer/camera.h"
#include "viewer/cut_segments.h"
#include "viewer/stretch_scale.h"
#include "viewer/view_layout.h"
#include "viewer/viewer_settings.h"

using namespace hcut::view;

namespace {
bool overlap(const Rect& a, const Rect& b) { return a.overlaps(b); }
ScreenRequest request(Layout l) {
  ScreenRequest r;
  r.width = 1280;
  r.height = 800;
  r.sidebar_w = 340;
  r.layout = l;
  r.caption_h = 112;
  r.colour_bar_w = 118;
  return r;
}
}  // namespace

TEST(ScreenLayout, ViewsStartRightOfTheSidebarAndNothingOverlaps) {
  for (Layout l : {Layout::Single, Layout::SideBySide, Layout::UV, Layout::UVPair, Layout::Grid}) {
    const ScreenLayout s = screen_layout(request(l));
    const auto [cols, rows] = grid_shape(l);
    ASSERT_EQ(s.count, cols * rows);
    EXPECT_FLOAT_EQ(s.sidebar.w, 340.0f);
    std::vector<Rect> all = {s.sidebar, s.colour_bar};
    for (int i = 0; i < s.count; ++i) {
      const ViewCell& v = s.views[i];
      EXPECT_GE(v.area.x, s.sidebar.right()) << i;
      EXPECT_LE(v.area.right(), s.colour_bar.x) << i;
      EXPECT_GT(v.area.w, 100.0f);
      EXPECT_GT(v.area.h, 100.0f);
      // The caption lies beneath its view, as wide as it.
      EXPECT_FLOAT_EQ(v.caption.y, v.area.y + v.area.h);
      EXPECT_FLOAT_EQ(v.caption.w, v.area.w);
      EXPECT_LE(v.caption.y + v.caption.h, 800.0f + 1e-3f);
      all.push_back(v.area);
      all.push_back(v.caption);
    }
    for (std::size_t a = 0; a < all.size(); ++a)
      for (std::size_t b = a + 1; b < all.size(); ++b) EXPECT_FALSE(overlap(all[a], all[b])) << a << " " << b;
  }
}

TEST(ScreenLayout, GridIsAColumnPerMethodSurfaceAboveUv) {
  const ScreenLayout s = screen_layout(request(Layout::Grid));
  ASSERT_EQ(s.count, 4);
  EXPECT_EQ(s.views[0].slot, 0);
  EXPECT_FALSE(s.views[0].uv);
  EXPECT_EQ(s.views[1].slot, 1);
  EXPECT_FALSE(s.views[1].uv);
  EXPECT_EQ(s.views[2].slot, 0);
  EXPECT_TRUE(s.views[2].uv);
  EXPECT_EQ(s.views[3].slot, 1);
  EXPECT_TRUE(s.views[3].uv);
  EXPECT_LT(s.views[0].area.y, s.views[2].area.y);
  EXPECT_FLOAT_EQ(s.views[0].area.x, s.views[2].area.x);
  const ScreenLayout uv = screen_layout(request(Layout::UVPair));
  EXPECT_TRUE(uv.views[0].uv && uv.views[1].uv);
  EXPECT_EQ(uv.views[0].slot, 0);
  EXPECT_EQ(uv.views[1].slot, 1);
}

TEST(ScreenLayout, HiddenSidebarGivesTheViewsTheWholeWidth) {
  ScreenRequest r = request(Layout::SideBySide);
  r.sidebar_w = 0;
  r.colour_bar_w = 0;
  const ScreenLayout s = screen_layout(r);
  EXPECT_FLOAT_EQ(s.sidebar.w, 0.0f);
  EXPECT_FLOAT_EQ(s.views[0].area.x, 0.0f);
  EXPECT_NEAR(s.views[1].area.right(), 1280.0f, 1e-3);
}

TEST(ScreenLayout, PixelRectsOfNeighboursNeitherOverlapNorLeaveAGap) {
  const ScreenLayout s = screen_layout(request(Layout::SideBySide));
  for (float scale : {1.0f, 2.0f, 3.0f}) {
    const auto a = pixel_rect(s.views[0].area, scale), b = pixel_rect(s.views[1].area, scale);
    const auto gap = static_cast<int>(std::lround(2.0f * scale));
    EXPECT_EQ(a[0] + a[2] + gap, b[0]) << scale;
  }
}

TEST(CameraFrame, TheModelFillsEightyPercentOfTheLimitingSide) {
  // A tall box seen from the front, and then a wide one: the limiting side is filled to 80%.
  for (double aspect : {0.6, 1.0, 2.0}) {
    std::vector<glm::vec3> pts;
    for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? 1.0f : -1.0f, i & 2 ? 2.0f : -2.0f, i & 4 ? 0.5f : -0.5f);
    Camera c;
    c.fit({-1, -2, -0.5}, {1, 2, 0.5});
    c.frame(pts, aspect, 0.8);
    const glm::dmat4 P = c.projection_matrix(aspect) * c.view_matrix();
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const auto& p : pts) {
      glm::dvec4 q = P * glm::dvec4(glm::dvec3(p), 1.0);
      q /= q.w;
      x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
    }
    EXPECT_NEAR(std::max(x1 - x0, y1 - y0), 1.6, 1e-3) << aspect;  // 80% of the NDC range 2
    EXPECT_NEAR(x0 + x1, 0.0, 1e-3) << aspect;                     // centred
    EXPECT_NEAR(y0 + y1, 0.0, 1e-3) << aspect;
    EXPECT_LE(std::max(x1 - x0, y1 - y0), 1.6 + 1e-3);
    // Reset returns to this framing.
    const CameraState framed = c.state();
    c.orbit(100, 30, 800);
    c.reset();
    EXPECT_EQ(c.state(), framed);
  }
}

TEST(CutSegments, BranchesBetweenNodesAndLoops) {
  // A torus cut along two loops through one vertex: two segments (the node has valence 4).
  const hcut::Mesh torus = hcut::make_torus({12, 8, 1.0, 0.3});
  std::vector<uint8_t> in_cut(torus.n_edges(), 0);
  // The loop around the tube and the loop along it, both through vertex 0: walk the edges whose both
  // ends lie on ring 0 or on column 0 of the grid (index = i * 8 + j).
  for (auto e : torus.edges()) {
    const auto h = torus.halfedge_handle(e, 0);
    const int a = torus.from_vertex_handle(h).idx(), b = torus.to_vertex_handle(h).idx();
    const bool ring = a / 8 == 0 && b / 8 == 0, column = a % 8 == 0 && b % 8 == 0;
    if (ring || column) in_cut[e.idx()] = 1;
  }
  const std::vector<int> seg = cut_segments(torus, in_cut);
  int max_seg = -1;
  for (std::size_t e = 0; e < seg.size(); ++e) {
    EXPECT_EQ(seg[e] >= 0, in_cut[e] != 0);
    max_seg = std::max(max_seg, seg[e]);
  }
  EXPECT_EQ(max_seg, 1);  // two segments
  std::vector<uint8_t> one_loop(torus.n_edges(), 0);
  for (auto e : torus.edges()) {
    const auto h = torus.halfedge_handle(e, 0);
    const int a = torus.from_vertex_handle(h).idx(), b = torus.to_vertex_handle(h).idx();
    if (a / 8 == 0 && b / 8 == 0) one_loop[e.idx()] = 1;
  }
  const std::vector<int> loop = cut_segments(torus, one_loop);
  for (std::size_t e = 0; e < loop.size(); ++e) EXPECT_EQ(loop[e], one_loop[e] ? 0 : -1);
  EXPECT_THROW(cut_segments(torus, std::vector<uint8_t>(3, 0)), std::invalid_argument);
}

TEST(StretchScale, OneScaleForBothMethods) {
  ParamDisplay a, b;
  a.stretch_max_shown = 1.7f;
  b.stretch_max_shown = 3.2f;
  EXPECT_FLOAT_EQ(shared_stretch_top({&a, &b}), 3.2f);
  EXPECT_FLOAT_EQ(shared_stretch_top({&b, &a}), 3.2f);
  EXPECT_FLOAT_EQ(shared_stretch_top({&a, nullptr}), 1.7f);
  EXPECT_FLOAT_EQ(shared_stretch_top({nullptr, nullptr}), 2.0f);
}

TEST(ViewerSettings, RoundTripAndBadValuesSkipped) {
  UiState ui;
  ui.layout = Layout::Grid;
  ui.style.color = ColorMode::Checkerboard;
  ui.uv_color = ColorMode::Plain;
  ui.iso_count = 37;
  ui.line_width = 5.5f;
  ui.colour_blind_palette = true;
  ui.sidebar_width = 412.0f;
  ui.sidebar_collapsed = true;
  CameraState cam;
  cam.distance = 7.25;
  cam.yaw = 0.5;
  const std::string text = settings_to_text(ui, RememberedCamera{"/models/a.off", cam});
  UiState back;
  const auto camera = settings_from_text(text, back);
  EXPECT_EQ(back.layout, Layout::Grid);
  EXPECT_EQ(back.style.color, ColorMode::Checkerboard);
  EXPECT_EQ(back.uv_color, ColorMode::Plain);
  EXPECT_EQ(back.iso_count, 37);
  EXPECT_FLOAT_EQ(back.line_width, 5.5f);
  EXPECT_TRUE(back.colour_blind_palette);
  EXPECT_FLOAT_EQ(back.sidebar_width, 412.0f);
  EXPECT_TRUE(back.sidebar_collapsed);
  ASSERT_TRUE(camera.has_value());
  EXPECT_EQ(camera->model, "/models/a.off");
  EXPECT_EQ(camera->state, cam);
  // Out of range, not numbers, a damaged camera: skipped, the defaults stay.
  UiState d;
  const auto none =
      settings_from_text("layout=9\niso_count=abc\nline_width=100\ncamera_model=/a\ncamera={\"x\":1}\n", d);
  EXPECT_EQ(d.layout, UiState{}.layout);
  EXPECT_EQ(d.iso_count, UiState{}.iso_count);
  EXPECT_FLOAT_EQ(d.line_width, UiState{}.line_width);
  EXPECT_FALSE(none.has_value());
}
