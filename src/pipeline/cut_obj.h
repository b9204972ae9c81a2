// The cut mesh as OBJ (contract, NOTES.md §2; `hcut cut --out` and the viewer's export): `v` = every input vertex in input order, `vt` = the
// UVs, one per disk vertex (omitted when uv == nullptr), faces `f v/vt` of the component that was
// cut, in the triangulated input's face order. Written through a temporary file and a rename
// (write_file_atomically), so a failure never leaves a partial file. Throws InputError on failure.
#pragma once

#include <string>

#include "mesh/mesh.h"
#include "param/param_result.h"
#include "pipeline/pipeline.h"

namespace hcut {

void write_cut_obj(const std::string& path, const Mesh& input, const PipelineResult& result, const MethodResult& method,
                   const ParamResult* uv);

}  // namespace hcut
