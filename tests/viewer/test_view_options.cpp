// hcut-view's command line (NOTES.md §2 contract plus the viewer's extensions).
#include <gtest/gtest.h>

#include "viewer/ui_state.h"
#include "viewer/view_options.h"

using namespace hcut::view;

TEST(ViewOptions, ContractFlags) {
  const ViewOptions o = parse_view_options({"m.off", "--source", "12", "--method", "compare", "--param", "circle",
                                            "--screenshot", "out.png", "--size", "1600x800"});
  EXPECT_EQ(o.mesh_path, "m.off");
  EXPECT_EQ(o.source.value(), 12);
  EXPECT_EQ(o.method, ViewMethod::Compare);
  EXPECT_TRUE(o.param_circle);
  EXPECT_EQ(o.screenshot, "out.png");
  EXPECT_EQ(o.width, 1600);
  EXPECT_EQ(o.height, 800);
  EXPECT_TRUE(o.headless());
}

TEST(ViewOptions, DefaultsAreInteractive) {
  const ViewOptions o = parse_view_options({});
  EXPECT_TRUE(o.mesh_path.empty());
  EXPECT_FALSE(o.headless());
  EXPECT_EQ(o.method, ViewMethod::Field);
}

TEST(ViewOptions, BadUsage) {
  EXPECT_THROW(parse_view_options({"--source"}), UsageError);
  EXPECT_THROW(parse_view_options({"--source", "x"}), UsageError);
  EXPECT_THROW(parse_view_options({"--source", "-1"}), UsageError);
  EXPECT_THROW(parse_view_options({"--method", "magic"}), UsageError);
  EXPECT_THROW(parse_view_options({"--size", "100"}), UsageError);
  EXPECT_THROW(parse_view_options({"--size", "0x10"}), UsageError);
  EXPECT_THROW(parse_view_options({"--scale", "5"}), UsageError);
  EXPECT_THROW(parse_view_options({"a.off", "b.off"}), UsageError);
  EXPECT_THROW(parse_view_options({"--frobnicate"}), UsageError);
}

TEST(ViewOptions, UiReportGoesWithAScreenshotOfThePanel) {
  const ViewOptions o = parse_view_options({"--screenshot", "a.png", "--ui", "--ui-report", "a.json"});
  EXPECT_EQ(o.ui_report, "a.json");
  EXPECT_THROW(parse_view_options({"--ui-report", "a.json"}), UsageError);
  EXPECT_THROW(parse_view_options({"--screenshot", "a.png", "--ui-report", "a.json"}), UsageError);
  EXPECT_THROW(parse_view_options({"--screenshot", "a.png", "--ui", "--ui-report"}), UsageError);
}

TEST(ViewOptions, ReferenceCutsAndAnyPairSideBySide) {
  EXPECT_EQ(parse_view_options({"--method", "tree-cotree"}).method, ViewMethod::TreeCotree);
  EXPECT_EQ(parse_view_options({"--method", "greedy-basis"}).method, ViewMethod::GreedyBasis);
  const ViewOptions d = parse_view_options({"--method", "compare"});
  EXPECT_EQ(d.compare[0], hcut::CutMethod::Gu2002);
  EXPECT_EQ(d.compare[1], hcut::CutMethod::Crossing);
  for (const auto& args : {std::vector<std::string>{"--compare", "greedy-basis,crossing"},
                           std::vector<std::string>{"--method", "compare", "--compare", "greedy-basis,crossing"},
                           std::vector<std::string>{"--compare", "greedy-basis,crossing", "--method", "compare"}}) {
    const ViewOptions o = parse_view_options(args);
    EXPECT_EQ(o.method, ViewMethod::Compare);
    EXPECT_EQ(o.compare[0], hcut::CutMethod::GreedyBasis);
    EXPECT_EQ(o.compare[1], hcut::CutMethod::Crossing);
  }
  EXPECT_THROW(parse_view_options({"--compare", "greedy-basis"}), UsageError);
  EXPECT_THROW(parse_view_options({"--compare", "greedy-basis,foo"}), UsageError);
  EXPECT_THROW(parse_view_options({"--method", "crossing", "--compare", "gu2002,crossing"}), UsageError);
  EXPECT_THROW(parse_view_options({"--compare", "gu2002,crossing", "--method", "gu2002"}), UsageError);
}

TEST(ViewOptions, LayoutsPaletteCheckerAndReport) {
  // --view uv with compare: both maps side by side; 3d+uv: the 2x2 (implies compare).
  EXPECT_EQ(initial_ui_state(parse_view_options({"--method", "compare", "--view", "uv"})).layout, Layout::UVPair);
  EXPECT_EQ(initial_ui_state(parse_view_options({"--method", "crossing", "--view", "uv"})).layout, Layout::UV);
  const ViewOptions grid = parse_view_options({"--view", "3d+uv"});
  EXPECT_EQ(grid.method, ViewMethod::Compare);
  EXPECT_EQ(initial_ui_state(grid).layout, Layout::Grid);
  EXPECT_THROW(parse_view_options({"--view", "3d+uv", "--method", "crossing"}), UsageError);
  EXPECT_THROW(parse_view_options({"--view", "2d"}), UsageError);
  // The UV maps start coloured by stretch, the surface by distance, unless --colour says otherwise.
  const UiState uv = initial_ui_state(parse_view_options({"--method", "compare", "--view", "uv"}));
  EXPECT_EQ(uv.uv_color, ColorMode::Stretch);
  EXPECT_EQ(uv.style.color, ColorMode::Distance);
  EXPECT_EQ(initial_ui_state(parse_view_options({"--view", "uv", "--colour", "checker"})).uv_color,
            ColorMode::Checkerboard);
  EXPECT_TRUE(initial_ui_state(parse_view_options({"--palette", "colour-blind"})).colour_blind_palette);
  EXPECT_FALSE(initial_ui_state(parse_view_options({"--palette", "paper"})).colour_blind_palette);
  EXPECT_THROW(parse_view_options({"--palette", "pink"}), UsageError);
  EXPECT_FLOAT_EQ(initial_ui_state(parse_view_options({"--checker", "40"})).style.checker_count, 40.0f);
  EXPECT_THROW(parse_view_options({"--checker", "0"}), UsageError);
  const ViewOptions report = parse_view_options({"m.off", "--export-report", "r.png"});
  EXPECT_TRUE(report.headless());
  EXPECT_EQ(report.method, ViewMethod::Compare);
  EXPECT_THROW(parse_view_options({"--export-report", "r.json"}), UsageError);
  EXPECT_THROW(parse_view_options({"--export-report", "r.png", "--screenshot", "s.png"}), UsageError);
  EXPECT_THROW(parse_view_options({"--export-report", "r.png", "--method", "gu2002"}), UsageError);
}

// --distances: parsed as hcut cut's and carried by the panel's state (the cuts it gives are checked
// against hcut cut's by viewer_export_report_exact_trees).
TEST(ViewOptions, DistancesSetThePanelsTree) {
  EXPECT_EQ(parse_view_options({}).distances, hcut::CutDistances::Graph);
  EXPECT_EQ(parse_view_options({"--distances", "exact"}).distances, hcut::CutDistances::Exact);
  EXPECT_EQ(parse_view_options({"--distances", "graph"}).distances, hcut::CutDistances::Graph);
  EXPECT_THROW(parse_view_options({"--distances", "hops"}), UsageError);
  EXPECT_THROW(parse_view_options({"--distances"}), UsageError);
  EXPECT_EQ(initial_ui_state(parse_view_options({})).tree_distances, 0);
  EXPECT_EQ(tree_distances(initial_ui_state(parse_view_options({"--distances", "exact"}))), hcut::CutDistances::Exact);
  EXPECT_EQ(tree_distances(initial_ui_state(parse_view_options({"--distances", "graph"}))), hcut::CutDistances::Graph);
  EXPECT_EQ(tree_distances(initial_ui_state(parse_view_options({}))), hcut::CutDistances::Graph);
}

TEST(ViewOptions, SuggestSourceAndGeometryImage) {
  const ViewOptions o =
      parse_view_options({"m.off", "--suggest-source", "5", "--geometry-image", "513", "--screenshot", "o.png"});
  EXPECT_EQ(o.suggest_source, 5);
  EXPECT_EQ(o.geometry_image, 513);
  EXPECT_THROW(parse_view_options({"--suggest-source", "0"}), UsageError);
  EXPECT_THROW(parse_view_options({"--suggest-source", "65"}), UsageError);
  EXPECT_THROW(parse_view_options({"--geometry-image", "100"}), UsageError);   // not 2^k + 1
  EXPECT_THROW(parse_view_options({"--geometry-image", "33"}), UsageError);    // below 65
  EXPECT_THROW(parse_view_options({"--geometry-image", "2049"}), UsageError);  // above 1025
}

TEST(ViewOptions, ApproximateSetsThePanelsFastChoice) {
  const ViewOptions o = parse_view_options({"m.off", "--approximate", "1e-3", "--screenshot", "o.png"});
  EXPECT_EQ(o.approximate, 1e-3);
  EXPECT_EQ(initial_ui_state(o).approximate, 1e-3);
  EXPECT_EQ(initial_ui_state(parse_view_options({"m.off"})).approximate, 0);
  for (const char* bad : {"0", "-1", "x", "1e-3x", "inf", ""})
    EXPECT_THROW(parse_view_options({"--approximate", bad}), UsageError) << bad;
  EXPECT_THROW(parse_view_options({"--approximate"}), UsageError);
}
