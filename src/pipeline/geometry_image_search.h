// The geometry image of one method's cut that comes closest to the surface: several cuts of the
// surface are each mapped, mated and resampled (X. Gu, S. J. Gortler, H. Hoppe, "Geometry
// Images", SIGGRAPH 2002), and the remesh of lowest Hausdorff distance to the input is kept. What
// `hcut gim` writes and what the viewer's geometry-image window shows.
//
// Candidates, in this order (GeometryImageCuts::All):
// 1. "shortened": the pipeline's cut (loop-shortened) with its square map.
// 2. "stretch": every cut that Gu et al.'s augmentation keeps on the way (cut_augmentation.h, the
//    vertex of largest stretch sigma(v) joined to the cut while L2 falls), each with its map,
//    not only the last one.
// 3. "worst-sample": from the best candidate so far, the cut augmented by the shortest path from
//    the vertex where its remesh is farthest from the input (the interior disk vertex of largest
//    sigma(v) among the disk faces that hold the samples of the grid cell of the remesh's
//    farthest sample, or of the input face of the input's farthest sample; when all of those are
//    on the cut, among their neighbours), the farther of the two sides first and, when that does
//    not lower the distance, the other; kept while the Hausdorff distance falls, at most
//    worst_sample_steps paths.
// Each candidate's map is mated first (param/mated_boundary.h) unless `mate` is off, then
// resampled (geometry_image.h) and measured (hausdorff_distance.h). With split_chords (and
// mate), the disk's chords are split first (geometry_image_disk.h) and the map is mated onto the
// square with straight sides, so that no lifted arc hangs outside the square; when that map has
// a flipped face, the unsplit disk is mated with its lifted arcs. A remesh that is one closed
// surface of the input's genus (with the input's boundary loops) is preferred to one that is not;
// among those, the lowest Hausdorff distance wins (the first on a tie).
// GeometryImageCuts::Shortened resamples candidate 1 only, Augmented the last cut of 2 only.
//
// Preconditions: r is run_pipeline()'s result with the method's square map and no augmentation
// (PipelineOptions::augment false); options.image.size valid (geometry_image.h). Throws
// std::invalid_argument otherwise; the errors of make_geometry_image() when every candidate
// fails to resample (the first candidate's error); hcut::Cancelled through `progress`.
#pragma once

#include <string>
#include <vector>

#include "cut/cut_graph.h"
#include "cut/disk_mesh.h"
#include "mesh/progress.h"
#include "mesh/topology.h"
#include "param/mated_boundary.h"
#include "param/param_result.h"
#include "pipeline/geometry_image.h"
#include "pipeline/hausdorff_distance.h"
#include "pipeline/pipeline.h"

namespace hcut {

enum class GeometryImageCuts { Shortened, Augmented, All };

struct GeometryImageSearchOptions {
  GeometryImageOptions image;                           // the grid size
  BoundaryPlacement boundary = BoundaryPlacement::Arc;  // of the augmented cuts' maps (as the pipeline's)
  bool mate = true;                                     // mate each map's boundary before resampling
  bool split_chords = true;                             // split the chords and mate onto straight sides
  GeometryImageCuts cuts = GeometryImageCuts::All;
  int augment_max_steps = 12;  // the stretch augmentation's paths at most
  int worst_sample_steps = 4;  // worst-sample paths at most (0: none)
};

struct GeometryImageCandidate {
  std::string cut;  // "shortened", "stretch" or "worst-sample"
  int paths = 0;    // paths added to the shortened cut
  double l2 = 0;    // L2 of the resampled map (mated when it was)
  bool mated = false;
  bool closed = false;   // remesh: one closed surface of the input's genus and boundary loops
  double fraction = 0;   // Hausdorff distance / the input's bounding-box diagonal (inf: resampling failed)
  std::string failure;   // why resampling failed (empty when it did not)
};

struct GeometryImageSearchResult {
  CutGraph cut;                  // the kept candidate's cut
  DiskMesh disk;                 // that cut opened
  DiskMesh sampled;              // the disk resampled: disk, or disk with its chords split
  ParamResult map;               // its map (of disk) before mating
  MatedBoundaryResult mated;     // mated.param is the map (of sampled) that was resampled
  GeometryImage image;           // the resampled grid and its stitched remesh
  Topology topology;             // of image.remesh
  HausdorffResult hausdorff;     // image.remesh against the input
  std::vector<GeometryImageCandidate> candidates;  // every candidate, in the order above
  int kept = 0;                                    // index into candidates
  int stretch_steps = 0;                           // paths the stretch augmentation kept
  double mate_time = 0, resample_time = 0, hausdorff_time = 0, augment_time = 0;  // seconds, all candidates
};

GeometryImageSearchResult search_geometry_image(const PipelineResult& r, CutMethod method,
                                                const GeometryImageSearchOptions& options = {},
                                                const Progress& progress = {});

}  // namespace hcut
