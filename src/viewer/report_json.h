// The numbers of the export report as JSON: per method exactly the fields `hcut cut --json` prints for
// the same run (NOTES.md §2: cut_edges in input indices, cut_length, disk, stretch, classes), read from
// the same pipeline result, so the report and the CLI agree number for number.
#pragma once

#include <array>
#include <string>

#include "pipeline/pipeline.h"

namespace hcut::view {

// {"model": path, "source": v_s, "genus": g, "param": "square"|"circle",
//  "methods": [{"method": name, "cut_edges": [[a, b], ...], "cut_length": L,
//               "cut_length_before_shortening": L0, "disk": {...}, "stretch": {...}, "classes": {...},
//               "time_s": {...}}, ...]}
// Throws std::invalid_argument when the PipelineResult lacks one of the methods or its parameterization.
// `picture` (a JSON value, empty: none) is added as "picture": what the report's PNG shows.
std::string report_json(const PipelineResult& result, const std::string& model_path, int source,
                        const std::array<CutMethod, 2>& methods, bool circle, ClassRule rule,
                        const std::string& picture = "");

}  // namespace hcut::view
