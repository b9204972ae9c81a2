// Which panel controls have an effect in the current view, and why not when they have none: a
// control without effect is drawn disabled, showing the value that is drawn, with the reason as its
// tooltip. GL-free.
#pragma once

#include <array>
#include <string>

#include "viewer/ui_state.h"

namespace hcut::view {

// What exists in the scene (the panel's other inputs come from UiState).
struct SceneFacts {
  bool field = false;                       // a geodesic field from v_s
  bool classes = false;                     // edge classes (after a run of the methods)
  std::array<bool, 2> cut{false, false};    // per method (0 gu2002, 1 crossing): a cut exists
  std::array<bool, 2> param{false, false};  // per method: a parameterization of the chosen shape exists
};

struct Availability {
  bool enabled = true;
  std::string why_not;  // empty when enabled
};

struct ControlAvailability {
  Availability isolines;            // the isolines checkbox, count and width
  std::array<Availability, 2> cut;  // "cut of the original", "cut of paths crossing"
  Availability classes;             // the four edge-class checkboxes
  Availability export_obj;          // "Export OBJ" for ui.export_method
};

ControlAvailability control_availability(const UiState& ui, const SceneFacts& scene);

// The value a checkbox shows: the user's choice where it has an effect, else unticked.
inline bool shown_value(bool chosen, const Availability& a) { return chosen && a.enabled; }

}  // namespace hcut::view
