// hcut.geodesic, hcut.geodesic_field, hcut.isolines
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "geodesic/exact_geodesic.h"
#include "geodesic/isolines.h"
#include "geodesic/linear_isolines.h"
#include "geodesic/wavefront_distances.h"
#include "python/bindings.h"
#include "python/interruptible_call.h"
#include "python/numpy_mesh.h"

namespace hcut::python {
namespace {

// A whole window field with the mesh it was computed on (exact isolines need both).
struct FieldOnMesh {
  Mesh mesh;
  GeodesicField field;
};

ExactGeodesicOptions geodesic_options(const py::object& approximate, const char* function) {
  ExactGeodesicOptions o;
  o.merge_tolerance = approximate_tolerance(approximate, function);
  return o;
}

std::shared_ptr<FieldOnMesh> compute_field(const py::object& V, const py::object& F, long long source,
                                           const py::object& approximate, const py::object& progress,
                                           const py::object& cancel, const char* function) {
  const MeshArrays arrays(V, F, function);
  arrays.check_source(source);
  ExactGeodesicOptions options = geodesic_options(approximate, function);
  std::shared_ptr<FieldOnMesh> result;
  LoadReport report;
  run_interruptible(
      [&](const Progress& p) {
        result.reset(new FieldOnMesh{arrays.build(&report), GeodesicField{}});  // the mesh built in place
        options.progress = p;
        result->field = compute_exact_geodesic(result->mesh, static_cast<int>(source), options);
      },
      progress, cancel);
  warn_repairs(report);
  return result;
}

// hcut.geodesic's distances: exact ones from the distances-only wavefront engine (as `hcut
// geodesic` without --field), approximate ones from the MMP engine's merging algorithm.
std::vector<double> compute_distances(const py::object& V, const py::object& F, long long source,
                                      const py::object& approximate, const py::object& progress,
                                      const py::object& cancel, const char* function) {
  const ExactGeodesicOptions mmp = geodesic_options(approximate, function);
  if (mmp.merge_tolerance > 0)
    return std::move(compute_field(V, F, source, approximate, progress, cancel, function)->field.vertex_distance);
  const MeshArrays arrays(V, F, function);
  arrays.check_source(source);
  std::vector<double> distance;
  LoadReport report;
  run_interruptible(
      [&](const Progress& p) {
        const Mesh mesh = arrays.build(&report);
        WavefrontDistanceOptions options;
        options.progress = p;
        distance = compute_wavefront_distances(mesh, static_cast<int>(source), options);
      },
      progress, cancel);
  warn_repairs(report);
  return distance;
}

// The isoline values: one number or a sequence of numbers.
std::vector<double> isoline_values(const py::object& values) {
  std::vector<double> out;
  if (py::isinstance<py::float_>(values) || py::isinstance<py::int_>(values))
    out.push_back(values.cast<double>());
  else
    out = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values).cast<std::vector<double>>();
  for (double v : out)
    if (!std::isfinite(v)) throw py::value_error("hcut.isolines: values must be finite numbers");
  return out;
}

py::list polylines_to_python(const std::vector<std::vector<Vec3>>& lines) {
  py::list out;
  for (const auto& line : lines) {
    py::array_t<double> a({static_cast<py::ssize_t>(line.size()), py::ssize_t{3}});
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < line.size(); ++i)
      for (int c = 0; c < 3; ++c) w(i, c) = line[i][c];
    out.append(a);
  }
  return out;
}

}  // namespace

void bind_geodesic(py::module_& m) {
  py::class_<FieldOnMesh, std::shared_ptr<FieldOnMesh>>(m, "GeodesicField",
                                                        "The whole window field of hcut.geodesic_field "
                                                        "(for exact isolines).")
      .def_property_readonly("source", [](const FieldOnMesh& f) { return f.field.source; })
      .def_property_readonly(
          "distances", [](const FieldOnMesh& f) { return to_array(f.field.vertex_distance); },
          "per-vertex distances (float64, +inf where not reached)")
      .def_property_readonly(
          "windows", [](const FieldOnMesh& f) { return f.field.windows.size(); }, "number of windows kept on the edges")
      .def_property_readonly("exact", [](const FieldOnMesh& f) { return f.field.merge_tolerance == 0; })
      .def("__repr__", [](const FieldOnMesh& f) {
        return "<hcut.GeodesicField source=" + std::to_string(f.field.source) +
               " vertices=" + std::to_string(f.field.vertex_distance.size()) +
               " windows=" + std::to_string(f.field.windows.size()) +
               (f.field.merge_tolerance == 0 ? " exact>" : " approximate>");
      });

  m.def(
      "geodesic",
      [](const py::object& V, const py::object& F, long long source, const py::object& approximate,
         const py::object& progress, const py::object& cancel) {
        return take_array(compute_distances(V, F, source, approximate, progress, cancel, "hcut.geodesic"));
      },
      py::arg("V"), py::arg("F"), py::arg("source"), py::arg("approximate") = py::none(), py::kw_only(),
      py::arg("progress") = py::none(), py::arg("cancel") = py::none(),
      R"(Geodesic distances from vertex `source` to every vertex (float64, n; +inf where not reached).

Exact unless approximate=T (the distances-only wavefront engine of Qin et al. 2016, as the CLI's
`hcut geodesic` without --field; hcut.geodesic_field keeps the MMP window field); approximate=T: Surazhsky's approximate
algorithm, merging windows where that moves distances by at most T times the bounding-box
diagonal per merge (the CLI's --approximate T). Same values as `hcut geodesic --out`.)");

  m.def(
      "geodesic_field",
      [](const py::object& V, const py::object& F, long long source, const py::object& approximate,
         const py::object& progress, const py::object& cancel) {
        return compute_field(V, F, source, approximate, progress, cancel, "hcut.geodesic_field");
      },
      py::arg("V"), py::arg("F"), py::arg("source"), py::arg("approximate") = py::none(), py::kw_only(),
      py::arg("progress") = py::none(), py::arg("cancel") = py::none(),
      "As hcut.geodesic, but returns the whole window field (hcut.GeodesicField) for exact isolines.");

  m.def(
      "isolines",
      [](const py::object& V, const py::object& F, const py::object& d_or_field, const py::object& values) {
        const MeshArrays arrays(V, F, "hcut.isolines");
        const std::vector<double> vs = isoline_values(values);
        std::vector<std::vector<std::vector<Vec3>>> lines(vs.size());
        LoadReport report;  // repairs are not warned about again here
        if (py::isinstance<FieldOnMesh>(d_or_field)) {
          const auto field = d_or_field.cast<std::shared_ptr<FieldOnMesh>>();
          run_interruptible(
              [&](const Progress&) {
                if (!arrays.same_as(field->mesh))
                  throw std::invalid_argument("hcut.isolines: the field was computed on another mesh than (V, F)");
                for (std::size_t i = 0; i < vs.size(); ++i)
                  lines[i] = geodesic_isolines(field->mesh, field->field, vs[i]);
              },
              py::none(), py::none());
        } else {
          const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d_or_field);
          if (!d || d.ndim() != 1 || d.shape(0) != arrays.n_vertices())
            throw py::value_error("hcut.isolines: d must be an hcut.GeodesicField or one value per vertex (shape (" +
                                  std::to_string(arrays.n_vertices()) + ",))");
          const std::span<const double> f(d.data(), static_cast<std::size_t>(d.shape(0)));  // read in place
          run_interruptible(
              [&](const Progress&) {
                const Mesh mesh = arrays.build(&report);
                for (std::size_t i = 0; i < vs.size(); ++i) lines[i] = linear_isolines(mesh, f, vs[i]);
              },
              py::none(), py::none());
        }
        py::list out;
        for (const auto& l : lines) out.append(polylines_to_python(l));
        return out;
      },
      py::arg("V"), py::arg("F"), py::arg("d_or_field"), py::arg("values"),
      R"(Isolines where the distance equals each of `values` (a number or a sequence).

Returns one list per value of polylines, each a float64 (k, 3) array; closed isolines repeat
their first point. With an hcut.GeodesicField (hcut.geodesic_field) the crossings are exact on
the windows; with per-vertex values d (e.g. hcut.geodesic's) the function is interpolated
linearly over each face.)");
}

}  // namespace hcut::python
