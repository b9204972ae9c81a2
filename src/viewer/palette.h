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
inline constexpr glm::vec3 kPaleYellow{1.00f, 0.95f, 0.60f};      // Ê when a cut is shown too
inline constexpr glm::vec3 kCutGu2002 = kYellow;                  // the original's cut
inline constexpr glm::vec3 kCutCrossing = kRed;                   // the paths-crossing cut
inline constexpr glm::vec3 kCutTreeCotree{0.00f, 0.85f, 0.90f};   // cyan
inline constexpr glm::vec3 kCutGreedyBasis{0.90f, 0.20f, 0.85f};  // magenta

inline constexpr glm::vec3 cut_colour(CutMethod m) {
  return m == CutMethod::Gu2002       ? kCutGu2002
         : m == CutMethod::Crossing   ? kCutCrossing
         : m == CutMethod::TreeCotree ? kCutTreeCotree
                                      : kCutGreedyBasis;
}
inline constexpr const char* cut_colour_name(CutMethod m) {
  return m == CutMethod::Gu2002       ? "yellow"
         : m == CutMethod::Crossing   ? "red"
         : m == CutMethod::TreeCotree ? "cyan"
                                      : "magenta";
}
inline constexpr glm::vec3 kUVBoundary{0.95f, 0.10f, 0.10f};
inline constexpr glm::vec3 kCandidate{1.00f, 0.50f, 0.00f};  // the suggest-v_s candidates' markers (orange)
inline constexpr glm::vec3 kOutline{0.04f, 0.04f, 0.05f};    // the dark rim of a cut line

// The colour-blind-safe alternative (Okabe & Ito 2008, "Color Universal Design"): classes and cuts in
// hues that stay apart under protanopia, deuteranopia and tritanopia; no cut shares a class's colour.
namespace colour_blind {
inline constexpr glm::vec3 kGreen{0.00f, 0.62f, 0.45f};           // bluish green
inline constexpr glm::vec3 kBlue{0.00f, 0.45f, 0.70f};            // blue
inline constexpr glm::vec3 kRed{0.84f, 0.37f, 0.00f};             // vermillion
inline constexpr glm::vec3 kYellow{0.94f, 0.89f, 0.26f};          // yellow
inline constexpr glm::vec3 kCutGu2002{0.90f, 0.62f, 0.00f};       // orange
inline constexpr glm::vec3 kCutCrossing{0.80f, 0.47f, 0.65f};     // reddish purple
inline constexpr glm::vec3 kCutTreeCotree{0.34f, 0.71f, 0.91f};   // sky blue
inline constexpr glm::vec3 kCutGreedyBasis{0.97f, 0.97f, 0.97f};  // white
}  // namespace colour_blind

// The four edge classes (green, blue, red, yellow order) in the chosen palette.
inline constexpr glm::vec3 class_colour(int k, bool cb) {
  constexpr glm::vec3 paper[4] = {kGreen, kBlue, kRed, kYellow};
  constexpr glm::vec3 alt[4] = {colour_blind::kGreen, colour_blind::kBlue, colour_blind::kRed, colour_blind::kYellow};
  return cb ? alt[k & 3] : paper[k & 3];
}
inline constexpr glm::vec3 cut_colour(CutMethod m, bool cb) {
  if (!cb) return cut_colour(m);
  return m == CutMethod::Gu2002       ? colour_blind::kCutGu2002
         : m == CutMethod::Crossing   ? colour_blind::kCutCrossing
         : m == CutMethod::TreeCotree ? colour_blind::kCutTreeCotree
                                      : colour_blind::kCutGreedyBasis;
}
inline constexpr const char* cut_colour_name(CutMethod m, bool cb) {
  if (!cb) return cut_colour_name(m);
  return m == CutMethod::Gu2002       ? "orange"
         : m == CutMethod::Crossing   ? "purple"
         : m == CutMethod::TreeCotree ? "sky blue"
                                      : "white";
}
inline constexpr const char* class_colour_name(int k, bool cb) {
  constexpr const char* paper[4] = {"green", "blue", "red", "yellow"};
  constexpr const char* alt[4] = {"bluish green", "blue", "vermillion", "yellow"};
  return cb ? alt[k & 3] : paper[k & 3];
}

// Colours of the cut's segments (branches between nodes of the cut graph), shared by the 3D cut and
// the UV boundary so that an edge's two copies on the boundary match it. Categorical: neighbours in
// the list differ in hue and lightness; the colour-blind set is Okabe & Ito's.
inline constexpr int kSegmentColours = 8;
inline constexpr glm::vec3 segment_colour(int branch, bool cb) {
  constexpr glm::vec3 paper[kSegmentColours] = {{0.12f, 0.47f, 0.71f}, {1.00f, 0.50f, 0.05f}, {0.17f, 0.63f, 0.17f},
                                                {0.84f, 0.15f, 0.16f}, {0.58f, 0.40f, 0.74f}, {0.09f, 0.75f, 0.81f},
                                                {0.89f, 0.47f, 0.76f}, {0.74f, 0.74f, 0.13f}};
  constexpr glm::vec3 alt[kSegmentColours] = {{0.90f, 0.62f, 0.00f}, {0.34f, 0.71f, 0.91f}, {0.00f, 0.62f, 0.45f},
                                              {0.94f, 0.89f, 0.26f}, {0.00f, 0.45f, 0.70f}, {0.84f, 0.37f, 0.00f},
                                              {0.80f, 0.47f, 0.65f}, {0.97f, 0.97f, 0.97f}};
  const int i = branch < 0 ? 0 : branch % kSegmentColours;
  return cb ? alt[i] : paper[i];
}

inline constexpr glm::vec3 kBackground{0.13f, 0.14f, 0.16f};
inline constexpr glm::vec3 kSurface{0.78f, 0.78f, 0.80f};
inline constexpr glm::vec3 kBackFace{0.72f, 0.33f, 0.55f};

}  // namespace hcut::view::palette
