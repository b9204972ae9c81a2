#include "viewer/ui_state.h"

namespace hcut::view {

UiState initial_ui_state(const ViewOptions& options) {
  UiState ui;
  ui.param_circle = options.param_circle;
  switch (options.method) {
    case ViewMethod::Field: ui.single_method = -1; break;
    case ViewMethod::Gu2002: ui.single_method = 0; break;
    case ViewMethod::Crossing: ui.single_method = 1; break;
    case ViewMethod::TreeCotree:
    case ViewMethod::GreedyBasis:
      // A reference cut alone: shown in the right-hand slot.
      ui.slot_method[1] = options.method == ViewMethod::TreeCotree ? CutMethod::TreeCotree : CutMethod::GreedyBasis;
      ui.single_method = 1;
      break;
    case ViewMethod::Compare:
      ui.layout = Layout::SideBySide;
      ui.slot_method = options.compare;
      break;
  }
  if (options.view == ViewKind::UV) ui.layout = options.method == ViewMethod::Compare ? Layout::UVPair : Layout::UV;
  if (options.view == ViewKind::SurfaceAndUV) ui.layout = Layout::Grid;
  ui.colour_blind_palette = options.colour_blind;
  if (options.checker > 0) ui.style.checker_count = static_cast<float>(options.checker);
  if (options.colour >= 0) ui.uv_color = static_cast<ColorMode>(options.colour);
  if (options.colour >= 0) ui.style.color = static_cast<ColorMode>(options.colour);
  if (options.show_classes) ui.show_class = {true, true, true, true};
  if (options.wireframe) ui.style.wireframe = true;
  ui.source_edit = options.source.value_or(0);
  ui.locus_classes = options.locus_classes;
  ui.tree_distances = options.distances == CutDistances::Exact ? 1 : 0;
  ui.approximate = options.approximate;
  return ui;
}

CutDistances tree_distances(const UiState& ui) {
  return ui.tree_distances == 1 ? CutDistances::Exact : CutDistances::Graph;
}

}  // namespace hcut::view
