// Edge classes of the paths-crossing method (paper 5.1-5.3, NOTES.md §1), kept for the viewer.
#pragma once

#include <cstdint>
#include <vector>

namespace hcut {

struct EdgeClasses {
  // Per edge index; flags, not exclusive: green/blue are the raw detections, red = Ẽ after pruning
  // (green ∪ blue minus dangling edges), yellow = Ê (neighbours of red that are not red).
  std::vector<uint8_t> green, blue, red, yellow;
  int n_green = 0, n_blue = 0, n_red = 0, n_yellow = 0;
  // The locus detector's own detections (classify_edges_locus): edges where the geodesic direction
  // jumps; red is then (green ∪ jump) pruned, and blue stays empty. Empty for the paper's rules.
  std::vector<uint8_t> jump;
  int n_jump = 0;
  // Z2 homology rank of red and of red ∪ yellow in the surface (-1: not computed).
  int h1_red = -1, h1_rho = -1;
};

}  // namespace hcut
