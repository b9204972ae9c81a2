// The whole window field as a JSON file (hcut geodesic --field), for tools outside the project.
//
// {"format":"hcut-geodesic-field","version":1,"source":V,"vertices":N,"complete":true|false,
//  "stop_radius":R,"merge_tolerance":T,
//  "window":["b0","b1","sx","sy","sigma","face_p","edge_p","source_vertex","pseudo_source"],
//  "edges":[{"a":A,"b":B,"length":L,"windows":[[b0,b1,sx,sy,sigma,face_p,edge_p,source_vertex,pseudo_source],...]},...]}
//
// One entry of "edges" per mesh edge, in edge order (edge_p indexes this list; face_p the mesh's
// faces, in the input's face order). a and b are the edge's endpoints (input vertex indices): the
// edge frame has a at x = 0 and b at x = L, and a window gives distance sigma + sqrt((x - sx)^2 +
// sy^2) for x in [b0, b1] (geodesic_field.h has the frame's y axis and where each kind of window
// comes from). An edge the source cannot reach has no windows. Doubles round-trip exactly (shortest
// representation); stop_radius is 0 unless the propagation stopped at a radius; merge_tolerance is
// 0 for the exact algorithm, else the approximate one's per-merge tolerance in mesh units.
#pragma once

#include <string>

#include "geodesic/geodesic_field.h"

namespace hcut {

// Writes `field` to `path` through a temporary file in the same folder and a rename: no partial
// file on failure. Precondition: field.windows_kept (std::invalid_argument otherwise). Throws
// hcut::InputError("<path>: ...") when it cannot write.
void write_field_json(const std::string& path, const GeodesicField& field);

}  // namespace hcut
