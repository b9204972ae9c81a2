// Cut augmentation (X. Gu, S. J. Gortler, H. Hoppe, "Geometry Images", SIGGRAPH 2002, section
// 3.2): parameterize the disk, find the interior vertex of largest stretch sigma(v)
// (stretch_minimizing.h), add the shortest edge path from it to the cut (cut/augment_cut.h), open
// and parameterize again; keep the new cut while the mesh L2 falls, stop at the first step that
// does not lower it, or at max_steps. Every cut tried is opened and verified as a disk
// (cut_open's check) before it is parameterized.
//
// Preconditions and errors: those of cut_open() and parameterize_stretch_minimizing(); the cut
// must open the mesh into a disk (AlgorithmError otherwise). Cancellation throws hcut::Cancelled.
#pragma once

#include <vector>

#include "cut/cut_graph.h"
#include "cut/disk_mesh.h"
#include "mesh/mesh.h"
#include "mesh/progress.h"
#include "param/param_result.h"
#include "param/stretch_minimizing.h"

namespace hcut {

struct CutAugmentationOptions {
  ParamOptions param;   // the parameterization that measures each step (its shape and boundary)
  int max_steps = 12;   // paths added at most
};

struct CutAugmentationResult {
  CutGraph cut;                    // the kept cut (the input cut when no step lowered L2)
  DiskMesh disk;                   // that cut opened
  DiskCheck disk_check;
  ParamResult param;               // its parameterization
  int steps = 0;                   // paths kept
  std::vector<double> l2_per_step; // L2 of the input cut's map, then of every cut tried (the last
                                   // one is the rejected rise unless max_steps was reached)
  std::vector<int> added_vertices; // the vertex each kept path reaches (mesh indices)
};

CutAugmentationResult augment_cut_until_stretch_stops_falling(const Mesh& mesh, const CutGraph& cut,
                                                              const CutAugmentationOptions& options,
                                                              const Progress& progress = {});

}  // namespace hcut
