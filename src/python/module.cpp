// The Python module hcut: numpy arrays in and out, over the same engine calls as the CLI.
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <memory>
#include <utility>

#include "hcut_version.h"
#include "mesh/errors.h"
#include "mesh/progress.h"
#include "python/bindings.h"
#include "python/numpy_mesh.h"

namespace hcut::python {

py::array_t<int32_t> input_edge_array(const PipelineResult& r, const std::vector<uint8_t>& flags) {
  const std::vector<std::array<int, 2>> edges = input_edges(r, flags);
  py::array_t<int32_t> out({static_cast<py::ssize_t>(edges.size()), py::ssize_t{2}});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < edges.size(); ++i) o(i, 0) = edges[i][0], o(i, 1) = edges[i][1];
  return out;
}

std::unique_ptr<PipelineResult> run_on_arrays(const MeshArrays& arrays, const PipelineOptions& options,
                                              const Progress& progress, LoadReport& report) {
  // Only v_s's component is built (the whole mesh when it is one); the mesh is returned by its name,
  // which the compiler constructs in place (an OpenMesh mesh has no move, only copies).
  const auto build = [&](InputNumbering& numbering) {
    Mesh mesh = arrays.build(&report, options.source);
    if (!report.vertex_origin.empty()) {
      numbering.vertex = std::move(report.vertex_origin);
      numbering.face = std::move(report.face_origin);
    }
    return mesh;
  };
  return std::unique_ptr<PipelineResult>(new PipelineResult(run_pipeline(build, options, progress)));
}

}  // namespace hcut::python

PYBIND11_MODULE(hcut, m) {
  namespace py = pybind11;
  using namespace hcut::python;
  m.doc() =
      "hcut: cut closed high-genus triangle meshes into disks (gu2002, crossing) and parameterize them.\n"
      "Meshes are (V, F) numpy arrays: V float64 (n, 3), F int32 (m, 3), 0-based.\n"
      "Long calls release the GIL, take progress=callable(step, fraction) and cancel=CancelToken(),\n"
      "and stop on Ctrl-C (KeyboardInterrupt).";
  m.attr("__version__") = HCUT_VERSION;

  // InputError: bad input (the CLI's exit code 1), with the CLI's message.
  // InputError: bad input (the CLI's exit code 1), with the CLI's message.
  py::register_exception<hcut::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<hcut::AlgorithmError>(m, "AlgorithmError", PyExc_RuntimeError);
  py::register_exception<hcut::Cancelled>(m, "Cancelled", PyExc_RuntimeError);
  m.attr("InputWarning") = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("hcut.InputWarning", "A loader's warning (input accepted, but repaired or unusual).",
                                PyExc_UserWarning, nullptr));

  py::class_<hcut::CancelToken>(m, "CancelToken",
                                "Pass as cancel= to a long call; cancel() from another thread stops it "
                                "(hcut.Cancelled is raised).")
      .def(py::init<>())
      .def("cancel", &hcut::CancelToken::cancel)
      .def_property_readonly("cancelled", &hcut::CancelToken::cancelled);

  bind_load(m);
  bind_geodesic(m);
  bind_edge_classes(m);
  bind_cut(m);
}
