// The Help page's text besides the shortcuts (those come from shortcuts.h): the workflow from a model
// to its UV map, and what each colour of the edge classes and cuts means. GL-free.
#pragma once

#include <span>

namespace hcut::view {

struct HelpEntry {
  const char* title;
  const char* text;
};

// Steps in order: open a model, pick v_s, cuts, UV.
std::span<const HelpEntry> help_workflow();
// The line colours: green, blue, red, yellow (classes), the two cuts, and lines that overlap.
std::span<const HelpEntry> help_colours();

}  // namespace hcut::view
