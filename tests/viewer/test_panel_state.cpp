// The panel's state: which controls have an effect, the defaults, the job row, the model load, and
// where the panel goes for a window size.
#include <gtest/gtest.h>

#include "viewer/control_availability.h"
#include "viewer/job_status.h"
#include "viewer/model_load.h"
#include "viewer/panel_layout.h"
#include "viewer/ui_state.h"

using namespace hcut::view;

namespace {
SceneFacts everything() {
  SceneFacts f;
  f.field = f.classes = true;
  f.cut = {true, true};
  f.param = {true, true};
  return f;
}
}  // namespace

TEST(ControlAvailability, IsolinesOnlyWithPlainAndDistance) {
  UiState ui;
  for (ColorMode m : {ColorMode::Checkerboard, ColorMode::Stretch}) {
    ui.style.color = m;
    const ControlAvailability a = control_availability(ui, everything());
    EXPECT_FALSE(a.isolines.enabled);
    EXPECT_NE(a.isolines.why_not.find("plain"), std::string::npos);
    EXPECT_FALSE(shown_value(ui.style.isolines, a.isolines));  // drawn unticked
    EXPECT_TRUE(ui.style.isolines);                            // the choice is kept for later
  }
  for (ColorMode m : {ColorMode::Plain, ColorMode::Distance}) {
    ui.style.color = m;
    EXPECT_TRUE(control_availability(ui, everything()).isolines.enabled);
  }
}

TEST(ControlAvailability, NoCutCheckboxTickedBeforeACutExists) {
  // The viewer's start: field only, no cut yet.
  const UiState ui = initial_ui_state(parse_view_options({}));
  SceneFacts f;
  f.field = true;
  const ControlAvailability a = control_availability(ui, f);
  for (int m = 0; m < 2; ++m) {
    EXPECT_FALSE(a.cut[m].enabled);
    EXPECT_FALSE(shown_value(ui.show_cut[m], a.cut[m]));
    EXPECT_FALSE(a.cut[m].why_not.empty());
  }
  EXPECT_FALSE(a.classes.enabled);
  EXPECT_FALSE(a.export_obj.enabled);
}

TEST(ControlAvailability, CutOfTheOriginalIsDisabledWhileTheViewShowsCrossing) {
  UiState ui;
  ui.layout = Layout::Single;
  ui.single_method = 1;
  ControlAvailability a = control_availability(ui, everything());
  EXPECT_FALSE(a.cut[0].enabled);
  EXPECT_NE(a.cut[0].why_not.find("paths crossing"), std::string::npos);
  EXPECT_TRUE(a.cut[1].enabled);
  ui.single_method = -1;  // field only: neither cut is in view
  a = control_availability(ui, everything());
  EXPECT_FALSE(a.cut[0].enabled);
  EXPECT_FALSE(a.cut[1].enabled);
  ui.layout = Layout::SideBySide;
  a = control_availability(ui, everything());
  EXPECT_TRUE(a.cut[0].enabled);
  EXPECT_TRUE(a.cut[1].enabled);
  ui.layout = Layout::UV;
  a = control_availability(ui, everything());
  EXPECT_FALSE(a.cut[1].enabled);
  EXPECT_FALSE(a.classes.enabled);
}

TEST(UiDefaults, HeadlessCompareStartsLikeTheWindow) {
  const UiState window = initial_ui_state(parse_view_options({}));
  const UiState compare =
      initial_ui_state(parse_view_options({"m.off", "--method", "compare", "--screenshot", "o.png"}));
  const UiState uv = initial_ui_state(parse_view_options({"m.off", "--view", "uv", "--screenshot", "o.png"}));
  EXPECT_EQ(compare.layout, Layout::SideBySide);
  EXPECT_EQ(uv.layout, Layout::UV);
  for (const UiState* u : {&compare, &uv}) {
    EXPECT_EQ(u->style.color, window.style.color);
    EXPECT_EQ(u->style.isolines, window.style.isolines);
    EXPECT_EQ(u->style.wireframe, window.style.wireframe);
    EXPECT_EQ(u->show_cut, window.show_cut);
  }
  // What the command line says still wins.
  const UiState plain =
      initial_ui_state(parse_view_options({"--method", "compare", "--colour", "plain", "--wireframe"}));
  EXPECT_EQ(plain.style.color, ColorMode::Plain);
  EXPECT_TRUE(plain.style.wireframe);
}

TEST(JobStatus, CancelFreezesTheBarUntilTheJobStops) {
  JobStatus s;
  s.started("computing from v_s = 3");
  s.update(true, "cut (crossing)", 0.6);
  EXPECT_EQ(s.text(), "cut (crossing)");
  EXPECT_FLOAT_EQ(s.fraction(), 0.6f);
  EXPECT_TRUE(s.can_cancel());
  s.cancel_requested();
  EXPECT_FALSE(s.can_cancel());
  // The cancelled job still reports its last step at 100% before it notices: not shown.
  s.update(true, "preparing view", 1.0);
  EXPECT_EQ(s.text(), "cancelling...");
  EXPECT_FLOAT_EQ(s.fraction(), 0.6f);
  s.finished("done");  // a result that raced the cancel is not the outcome either
  EXPECT_EQ(s.text(), "cancelling...");
  s.update(false, "", 0.0);
  EXPECT_EQ(s.text(), "cancelled");
  EXPECT_FALSE(s.running());
}

TEST(JobStatus, OutcomesAndNotes) {
  JobStatus s;
  s.started("opening a.off");
  EXPECT_EQ(s.text(), "opening a.off");
  s.update(true, "", 0.0);  // no step yet: the "opening" text stays
  EXPECT_EQ(s.text(), "opening a.off");
  s.note("wrote x.png");  // a note does not replace a running job's step
  EXPECT_EQ(s.text(), "opening a.off");
  s.finished("failed: a.off: line 3: bad face");
  EXPECT_FALSE(s.running());
  EXPECT_EQ(s.text(), "failed: a.off: line 3: bad face");
  s.note("wrote x.png");
  EXPECT_EQ(s.text(), "wrote x.png");
}

TEST(ModelLoad, TheOldSourceIsHiddenWhileAnotherModelLoads) {
  ModelLoad l;
  EXPECT_TRUE(l.show_current_source());
  l.started();
  EXPECT_FALSE(l.show_current_source());
  l.ended_without_model();  // failed or cancelled: the old model and its v_s are shown again
  EXPECT_TRUE(l.show_current_source());
  l.started();
  l.model_arrived();
  EXPECT_TRUE(l.show_current_source());
}

TEST(PanelLayout, ScalesWithTheWindow) {
  const PanelLayout small = panel_layout(800, 500), mid = panel_layout(1280, 800), big = panel_layout(1600, 900);
  // At 800x500 the panel (full height at most) covers under a third of the window.
  EXPECT_LE(small.panel.w * small.panel.h, 0.33f * 800 * 500);
  EXPECT_LT(small.font_scale, 1.0f);
  EXPECT_LT(small.panel.w, mid.panel.w);
  EXPECT_LT(mid.panel.w, big.panel.w);
  EXPECT_FLOAT_EQ(big.font_scale, 1.0f);
  for (const PanelLayout* l : {&small, &mid, &big}) EXPECT_LE(l->panel.y + l->panel.h, 900.0f);
  EXPECT_LE(small.panel.y + small.panel.h, 500.0f);
}

TEST(PanelLayout, InfoBoxesStayRightOfThePanel) {
  const PanelLayout l = panel_layout(800, 500);
  // Centred under the left half of a side-by-side view (centre x = 200), 300 wide: would overlap.
  const float left = info_box_left(200, 300, l.panel.right(), 800);
  EXPECT_GE(left, l.panel.right());
  EXPECT_LE(left + 300, 800.0f);
  // Without the panel it stays centred.
  EXPECT_FLOAT_EQ(info_box_left(200, 300, 0, 800), 50.0f);
  // Far from the panel: untouched.
  EXPECT_FLOAT_EQ(info_box_left(600, 200, l.panel.right(), 800), 500.0f);
}

TEST(PanelLayout, TwoInfoBoxesThatWouldOverlapAreStacked) {
  const PanelLayout l = panel_layout(800, 500);
  Rect boxes[2];
  boxes[0].w = boxes[1].w = 330;
  boxes[0].h = boxes[1].h = 90;
  const float centres[2] = {200, 600};
  place_info_boxes(boxes, centres, 2, l.panel.right(), 800, 500);
  EXPECT_FALSE(boxes[0].overlaps(boxes[1]));
  for (const Rect& b : boxes) {
    EXPECT_FALSE(b.overlaps(l.panel));
    EXPECT_GE(b.x, 0.0f);
    EXPECT_LE(b.right(), 800.0f);
    EXPECT_GE(b.y, 0.0f);
    EXPECT_LE(b.y + b.h, 500.0f);
  }
  // In a wide window they stay under their views.
  const PanelLayout w = panel_layout(1600, 900);
  const float wide[2] = {400, 1200};
  place_info_boxes(boxes, wide, 2, w.panel.right(), 1600, 900);
  EXPECT_FLOAT_EQ(boxes[1].x, 1200 - 165);
  EXPECT_FLOAT_EQ(boxes[0].y, boxes[1].y);
}
