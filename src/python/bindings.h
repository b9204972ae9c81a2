// The parts of the Python module hcut, one file each (module.cpp puts them together).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mesh/mesh_io.h"
#include "pipeline/pipeline.h"

namespace hcut::python {

namespace py = pybind11;

void bind_load(py::module_& m);          // api_load.cpp: hcut.load
void bind_geodesic(py::module_& m);      // api_geodesic.cpp: hcut.geodesic, geodesic_field, isolines
void bind_edge_classes(py::module_& m);  // api_edge_classes.cpp: hcut.edge_classes
void bind_cut(py::module_& m);           // api_cut.cpp: hcut.cut, CutResult

// "paper" | "locus" -> ClassRule; ValueError naming `function` otherwise.
ClassRule class_rule(const std::string& rule, const char* function);

// approximate=None -> 0 (the exact geodesic), approximate=T -> T (the merge tolerance of
// Surazhsky's approximate algorithm, as the CLI's --approximate T); ValueError unless T > 0.
double approximate_tolerance(const py::object& approximate, const char* function);

// The edges flagged in `flags` (per edge of r.mesh) as a (k x 2) int32 array of input vertex
// indices, each edge once as [min, max], rows sorted: the CLI's edge lists.
py::array_t<int32_t> input_edge_array(const PipelineResult& r, const std::vector<uint8_t>& flags);

class MeshArrays;
// run_pipeline on the mesh built from `arrays`, which becomes the PipelineResult's mesh with no copy in
// between (the PipelineResult is made in place on the heap: moving a PipelineResult copies its OpenMesh mesh).
// Runs without the GIL, on run_interruptible's worker.
std::unique_ptr<PipelineResult> run_on_arrays(const MeshArrays& arrays, const PipelineOptions& options,
                                              const Progress& progress, LoadReport& report);

}  // namespace hcut::python
