// Automatic choice of v_s: K candidate sources by farthest-point sampling on the exact geodesic
// (the first referenced vertex, then repeatedly the vertex farthest from all chosen ones: exact
// MMP distances, compute_exact_geodesic, from each new candidate), every candidate through
// run_pipeline() with the requested methods and the square map, and the candidate of lowest
// square L2 per method. Candidates run in parallel on `jobs` threads; the result does not depend
// on `jobs` (each case is deterministic, ties go to the earlier candidate).
//
// Preconditions and errors: candidates >= 1 and 1 <= jobs <= 64 (std::invalid_argument); a mesh
// with no face (InputError). A candidate whose pipeline fails is kept in the table with its error
// and infinite L2; InputError when every candidate fails. Cancellation throws hcut::Cancelled.
#pragma once

#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/progress.h"
#include "pipeline/pipeline.h"

namespace hcut {

struct SourceSearchOptions {
  int candidates = 8;  // K (fewer when the component has fewer vertices)
  int jobs = 1;        // candidates run in parallel
  // Everything but the source: which methods run, boundary, augmentation. param_square is forced on.
  PipelineOptions pipeline;
};

struct SourceCandidate {
  int source = -1;         // input vertex index
  std::vector<double> l2;  // square L2 per method of SourceSearchResult::methods (+inf on error)
  std::string error;       // empty unless the pipeline failed on this source
};

struct SourceSearchResult {
  std::vector<CutMethod> methods;           // the methods run, in CutMethod order
  std::vector<SourceCandidate> candidates;  // in sampling order
  std::vector<int> best;                    // per method: index in candidates of the lowest square L2
};

SourceSearchResult search_source(const Mesh& input, const SourceSearchOptions& options, const Progress& progress = {});

}  // namespace hcut
