// The viewer's colours (NOTES.md §1: the figures' palette is part of the interface).
// Edge classes: green, blue, red (Ẽ after pruning), yellow (Ê). Cuts: the original method (Gu et al.
// 2002) in yellow and the paths-crossing cut in red, as in the paper's Figure 8; since yellow is also
// Ê, the legend says so, and Ê is drawn a paler yellow whenever a cut is shown with it. The two
// reference cuts have colours of their own, apart from the classes': tree-cotree cyan, the greedy
// system of loops magenta.
#pragma once

#include <glm/glm.hpp>

#include "pipeline/pipeline.h"

namespace hcut::view::palette {

inline constexpr glm::vec3 kGreen{0.10f, 0.85f, 0.20f};
inline constexpr glm::vec3 kBlue{0.15f, 0.40f, 1.00f};
inline constexpr glm::vec3 kRed{0.95f, 0.10f, 0.10f};
inline constexpr glm::vec3 kYellow{1.00f, 0.85f, 0.05f};
inline constexpr glm::vec3 kPaleYellow{1.00f, 0.95f, 0.60f};  // Ê when a cut is shown too
inline constexpr glm::vec3 kCutGu2002 = kYellow;               // the original's cut
inline constexpr glm::vec3 kCutCrossing = kRed;                // the paths-crossing cut
inline constexpr glm::vec3 kCutTreeCotree{0.00f, 0.85f, 0.90f}; // cyan
inline constexpr glm::vec3 kCutGreedyBasis{0.90f, 0.20f, 0.85f};// magenta

inline constexpr glm::vec3 cut_colour(CutMethod m) {
  return m == CutMethod::Gu2002     ? kCutGu2002
         : m == CutMethod::Crossing ? kCutCrossing
         : m == CutMethod::TreeCotree ? kCutTreeCotree
                                      : kCutGreedyBasis;
}
inline constexpr const char* cut_colour_name(CutMethod m) {
  return m == CutMethod::Gu2002 ? "yellow" : m == CutMethod::Crossing ? "red" : m == CutMethod::TreeCotree ? "cyan" : "magenta";
}
inline constexpr glm::vec3 kUVBoundary{0.95f, 0.10f, 0.10f};

inline constexpr glm::vec3 kBackground{0.13f, 0.14f, 0.16f};
inline constexpr glm::vec3 kSurface{0.78f, 0.78f, 0.80f};
inline constexpr glm::vec3 kBackFace{0.72f, 0.33f, 0.55f};

}  // namespace hcut::view::palette
