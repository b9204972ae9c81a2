// Cut augmentation (X. Gu, S. J. Gortler, H. Hoppe, "Geometry Images", SIGGRAPH 2002, section
// 3.2): parameterize the disk, find the interior vertex of largest stretch sigma(v)
// (stretch_minimizing.h), add the shortest edge path from it to the cut (cut/augment_cut.h), open
// and parameterize again; keep the new cut if the mesh L2 fell. When it did not, the next vertices
// in decreasing sigma (no two neighbours) are tried, up to tries_per_step in all; the loop stops
// at the first step where none lowers L2, or at max_steps. Every cut tried is opened and verified as a disk
// (cut_open's check) before it is parameterized.
//
// Each cut is scored on the map of `param`, except that with the optimized boundary the scoring
// map's descent is cut short (scoring_descent_iterations, scoring_polish_sweeps; the arc
// boundary's map scores itself), since the descent is most of the time of every try. The kept cut
// is then parameterized in full; of that map and its scoring map, the one of lower L2 is kept.
//
// Preconditions and errors: those of cut_open() and parameterize_stretch_minimizing(); the cut
// must open the mesh into a disk (AlgorithmError otherwise); std::invalid_argument for negative
// scoring iterations. Cancellation throws hcut::Cancelled.
#pragma once

#include <functional>
#include <vector>

#include "cut/cut_graph.h"
#include "cut/disk_mesh.h"
#include "mesh/mesh.h"
#include "mesh/progress.h"
#include "param/param_result.h"
#include "param/stretch_minimizing.h"

namespace hcut {

struct CutAugmentationOptions {
  ParamOptions param;      // the parameterization of the kept cut, and of each step (its shape and boundary)
  int max_steps = 12;      // paths added at most
  int tries_per_step = 3;  // candidate vertices tried per step before stopping
  // Optimized boundary: the scoring maps' L-BFGS iterations and polish sweeps at most
  // (SlidingBoundaryOptions' descent_iterations and polish_sweeps).
  int scoring_descent_iterations = 200;
  int scoring_polish_sweeps = 10;
  // Called with the input cut and then with every kept cut, as each is kept: the cut, its disk and
  // its scoring map (so a caller can weigh every intermediate cut, not only the last).
  std::function<void(const CutGraph& cut, const DiskMesh& disk, const ParamResult& map)> on_kept_cut;
};

struct CutAugmentationResult {
  CutGraph cut;   // the kept cut (the input cut when no step lowered L2)
  DiskMesh disk;  // that cut opened
  DiskCheck disk_check;
  ParamResult param;                // its parameterization (the full one, or its scoring map if lower)
  int steps = 0;                    // paths kept
  std::vector<double> l2_per_step;  // L2 of the input cut's scoring map, then after each kept step
                                    // (steps + 1 values, falling; param's L2 is at most the last)
  std::vector<double> l2_tried;     // scoring L2 of every augmented cut tried, kept or not, in order
  std::vector<int> added_vertices;  // the vertex each kept path reaches (mesh indices)
};

CutAugmentationResult augment_cut_until_stretch_stops_falling(const Mesh& mesh, const CutGraph& cut,
                                                              const CutAugmentationOptions& options,
                                                              const Progress& progress = {});

}  // namespace hcut
