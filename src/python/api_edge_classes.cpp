// hcut.edge_classes
#include <cmath>
#include <memory>
#include <string>

#include "python/bindings.h"
#include "python/interruptible_call.h"
#include "python/numpy_mesh.h"

namespace hcut::python {

ClassRule class_rule(const std::string& rule, const char* function) {
  if (rule == "paper") return ClassRule::Paper;
  if (rule == "locus") return ClassRule::Locus;
  throw py::value_error(std::string(function) + ": rule must be 'paper' or 'locus', got '" + rule + "'");
}

double approximate_tolerance(const py::object& approximate, const char* function) {
  if (approximate.is_none()) return 0;
  const double t = approximate.cast<double>();
  if (!(t > 0) || !std::isfinite(t))
    throw py::value_error(std::string(function) + ": approximate must be None or a tolerance T > 0");
  return t;
}

void bind_edge_classes(py::module_& m) {
  m.def(
      "edge_classes",
      [](const py::object& V, const py::object& F, long long source, const std::string& rule,
         const py::object& approximate, const py::object& progress, const py::object& cancel) {
        const MeshArrays arrays(V, F, "hcut.edge_classes");
        arrays.check_source(source);
        PipelineOptions o;
        o.source = static_cast<int>(source);
        o.run_crossing = false;
        o.run_gu2002 = false;
        o.classes = class_rule(rule, "hcut.edge_classes");
        o.approximate = approximate_tolerance(approximate, "hcut.edge_classes");
        o.compute_homology = false;
        std::unique_ptr<PipelineResult> r;
        LoadReport report;
        run_interruptible([&](const Progress& p) { r = run_on_arrays(arrays, o, p, report); }, progress, cancel);
        warn_repairs(report);
        py::dict out;
        out["green"] = input_edge_array(*r, r->classes.green);
        out["blue"] = input_edge_array(*r, r->classes.blue);
        out["red"] = input_edge_array(*r, r->classes.red);
        out["yellow"] = input_edge_array(*r, r->classes.yellow);
        return out;
      },
      py::arg("V"), py::arg("F"), py::arg("source"), py::arg("rule") = "paper", py::kw_only(),
      py::arg("approximate") = py::none(), py::arg("progress") = py::none(), py::arg("cancel") = py::none(),
      R"(The crossing method's edge classes from vertex `source` (paper 5.1-5.3, NOTES.md §1).

rule="paper": the paper's green/blue rules; rule="locus": the geodesic-direction jump detector.
approximate=T reads them from Surazhsky's approximate windows (hcut.geodesic's approximate).
Returns {"green", "blue", "red", "yellow"}: int32 (k, 2) arrays of input vertex indices, each
edge once as [min, max], rows sorted (the CLI's --classes-out lists). Computed on the connected
component that holds `source`.)");
}

}  // namespace hcut::python
