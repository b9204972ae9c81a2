#include "viewer/control_availability.h"

namespace hcut::view {
namespace {
Availability no(std::string why) { return {false, std::move(why)}; }

const char* method_name(int m) { return m == 0 ? "the original (gu2002)" : "paths crossing"; }
}  // namespace

ControlAvailability control_availability(const UiState& ui, const SceneFacts& scene) {
  ControlAvailability a;
  if (!isolines_drawn_with(ui.style.color))
    a.isolines = no("isolines are drawn with the plain and geodesic distance colours only");
  else if (!scene.field)
    a.isolines = no("no geodesic field yet: pick v_s (click the surface or Compute)");

  for (int m = 0; m < 2; ++m) {
    if (!scene.cut[m])
      a.cut[m] =
          no(scene.field ? "no cut of this method yet: tick 'cuts + maps' and Compute" : "no cut yet: pick v_s first");
    else if (ui.layout == Layout::UV)
      a.cut[m] = no("the UV layout shows the cut as the disk's boundary");
    else if (ui.layout == Layout::Single && ui.single_method != m)
      a.cut[m] = no(ui.single_method < 0 ? std::string("the view shows the geodesic field only: choose a method or "
                                                       "side by side")
                                         : std::string("the view shows ") + method_name(ui.single_method) +
                                               ": choose this method or side by side");
  }

  if (!scene.classes)
    a.classes =
        no(scene.field ? "no edge classes yet: they come with the cuts" : "no edge classes yet: pick v_s first");
  else if (ui.layout == Layout::UV)
    a.classes = no("edge classes are drawn on the surface, not in the UV layout");

  const int e = ui.export_method == 0 ? 0 : 1;
  if (!scene.param[e]) a.export_obj = no("no parameterization of this method yet: compute the cuts first");
  return a;
}

}  // namespace hcut::view
