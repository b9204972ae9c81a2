// hcut.cut -> hcut.CutResult
#include <cmath>
#include <memory>
#include <string>

#include "python/bindings.h"
#include "python/interruptible_call.h"
#include "python/numpy_mesh.h"

namespace hcut::python {
namespace {

// What `hcut cut --json` prints, as attributes, and the arrays behind it.
struct CutResult {
  std::string method, shape;
  int source = 0, genus = 0;
  double approximate = 0;  // the merge tolerance of an approximate geodesic; 0: exact
  double cut_length = 0, cut_length_before_shortening = 0;
  int disk_vertices = 0, disk_faces = 0, disk_euler = 0, boundary_loops = 0;
  py::object l2 = py::none(), linf = py::none(), flipped = py::none(), iterations = py::none();
  std::string boundary = "arc";  // with a parameterization: "arc" or "optimized"
  int bulged_chords = 0;
  py::list l2_history;  // normalized L2 of every solve, as the CLI prints it
  py::dict classes, time_s;
  py::array_t<int32_t> cut_edges;             // (k, 2) input vertex indices
  py::array_t<double> disk_V;                 // (n_disk, 3)
  py::array_t<int32_t> disk_F;                // (m, 3), disk face i from input face disk_face_to_input[i]
  py::array_t<int32_t> disk_to_input;         // (n_disk,) input vertex of each disk vertex
  py::array_t<int32_t> disk_face_to_input;    // (m,)
  py::object uv = py::none();                 // (n_disk, 2), None without a parameterization
  py::object face_stretch = py::none();       // (m,) normalized L2 per disk face
  py::object face_stretch_linf = py::none();  // (m,) normalized Linf per disk face

  // The CLI's JSON object (NOTES.md §2), as Python dicts and lists.
  py::dict as_json() const {
    py::dict j;
    j["method"] = method;
    j["source"] = source;
    j["genus"] = genus;
    j["geodesic"] = approximate > 0 ? "approximate" : "exact";
    if (approximate > 0) j["approximate"] = approximate;
    j["cut_edges"] = cut_edges.attr("tolist")();
    j["cut_length"] = cut_length;
    j["cut_length_before_shortening"] = cut_length_before_shortening;
    py::dict disk;
    disk["vertices"] = disk_vertices;
    disk["faces"] = disk_faces;
    disk["euler"] = disk_euler;
    disk["boundary_loops"] = boundary_loops;
    j["disk"] = disk;
    if (!l2.is_none()) {
      py::dict s;
      s["shape"] = shape;
      s["l2"] = l2;
      s["linf"] = linf;
      s["flipped"] = flipped;
      s["iterations"] = iterations;
      s["bulged_chords"] = bulged_chords;
      s["l2_history"] = l2_history;
      j["stretch"] = s;
      j["boundary"] = boundary;
    }
    j["classes"] = classes;
    j["time_s"] = time_s;
    return j;
  }
};

// Per-face and per-vertex vectors of `r` are moved into the arrays (r is spent afterwards).
CutResult make_result(PipelineResult& r, MethodResult& mr, ParamResult* p, const PipelineOptions& o,
                      const std::string& method, const std::string& param) {
  CutResult c;
  c.method = method;
  c.source = o.source;
  c.genus = r.genus;
  c.approximate = o.approximate;
  c.cut_edges = input_edge_array(r, mr.cut.in_cut);
  c.cut_length = mr.length;
  c.cut_length_before_shortening = mr.length_before;
  c.disk_vertices = mr.disk_check.vertices;
  c.disk_faces = mr.disk_check.faces;
  c.disk_euler = mr.disk_check.euler;
  c.boundary_loops = mr.disk_check.boundary_loops;
  if (p) {
    c.shape = param;
    c.l2 = py::float_(p->stretch.l2);
    c.linf = py::float_(p->stretch.linf);
    c.flipped = py::int_(p->stretch.flipped);
    c.iterations = py::int_(p->iterations);
    c.boundary = o.boundary == BoundaryPlacement::Optimized ? "optimized" : "arc";
    c.bulged_chords = p->bulged_chords;
    for (double l : p->l2_history) c.l2_history.append(l);
    c.uv = take_uv_array(std::move(p->uv));
    c.face_stretch = take_array(std::move(p->stretch.face_l2));
    c.face_stretch_linf = take_array(std::move(p->stretch.face_linf));
  }
  c.classes["rule"] = o.classes == ClassRule::Locus ? "locus" : "paper";
  c.classes["green"] = r.classes.n_green;
  c.classes["blue"] = r.classes.n_blue;
  c.classes["red"] = r.classes.n_red;
  c.classes["yellow"] = r.classes.n_yellow;
  c.classes["h1_red"] = r.classes.h1_red;
  c.classes["h1_rho"] = r.classes.h1_rho;
  c.time_s["geodesic"] = r.geodesic_time;
  c.time_s["classify"] = r.classify_time;
  c.time_s["cut"] = mr.time.cut;
  c.time_s["shorten"] = mr.time.shorten;
  c.time_s["param"] = mr.time.param;
  c.time_s["total"] = mr.time.total;

  const Mesh& disk = mr.disk.mesh;
  c.disk_V = vertex_array(disk);
  c.disk_F = face_array(disk);
  c.disk_to_input = py::array_t<int32_t>(static_cast<py::ssize_t>(mr.disk.input_vertex.size()));
  int32_t* to_input = c.disk_to_input.mutable_data();
  for (std::size_t i = 0; i < mr.disk.input_vertex.size(); ++i) to_input[i] = r.input_vertex[mr.disk.input_vertex[i]];
  c.disk_face_to_input = take_array(std::move(r.input_face));  // disk face i is mesh face i
  return c;
}

}  // namespace

void bind_cut(py::module_& m) {
  py::class_<CutResult>(m, "CutResult",
                        "The result of hcut.cut: the fields of `hcut cut --json` (as_json() gives that "
                        "object) and the arrays of the cut, the disk and its UV map.")
      .def_readonly("method", &CutResult::method)
      .def_readonly("source", &CutResult::source)
      .def_readonly("genus", &CutResult::genus)
      .def_readonly("cut_edges", &CutResult::cut_edges, "int32 (k, 2): input vertex indices, [min, max], sorted")
      .def_readonly("cut_length", &CutResult::cut_length)
      .def_readonly("cut_length_before_shortening", &CutResult::cut_length_before_shortening)
      .def_readonly("disk_vertices", &CutResult::disk_vertices)
      .def_readonly("disk_faces", &CutResult::disk_faces)
      .def_readonly("disk_euler", &CutResult::disk_euler, "Euler characteristic of the opened mesh (1: a disk)")
      .def_readonly("boundary_loops", &CutResult::boundary_loops, "boundary loops of the opened mesh (1)")
      .def_readonly("shape", &CutResult::shape, "'square' | 'circle' | '' (no parameterization)")
      .def_readonly("l2", &CutResult::l2, "normalized L2 stretch (None without a parameterization)")
      .def_readonly("linf", &CutResult::linf)
      .def_readonly("flipped", &CutResult::flipped)
      .def_readonly("iterations", &CutResult::iterations)
      .def_readonly("classes", &CutResult::classes)
      .def_readonly("time_s", &CutResult::time_s)
      .def_readonly("disk_V", &CutResult::disk_V, "float64 (n_disk, 3)")
      .def_readonly("disk_F", &CutResult::disk_F, "int32 (m, 3)")
      .def_readonly("disk_to_input", &CutResult::disk_to_input, "int32 (n_disk,): input vertex of each disk vertex")
      .def_readonly("disk_face_to_input", &CutResult::disk_face_to_input, "int32 (m,): input face of each disk face")
      .def_readonly("uv", &CutResult::uv, "float64 (n_disk, 2) or None")
      .def_readonly("face_stretch", &CutResult::face_stretch, "float64 (m,) normalized L2 per disk face, or None")
      .def_readonly("face_stretch_linf", &CutResult::face_stretch_linf)
      .def("as_json", &CutResult::as_json, "the object `hcut cut --json` prints for the same call")
      .def("__repr__", [](const CutResult& c) {
        std::string s = "<hcut.CutResult " + c.method + " source=" + std::to_string(c.source) +
                        " genus=" + std::to_string(c.genus) + " cut_edges=" + std::to_string(c.cut_edges.shape(0)) +
                        " disk_euler=" + std::to_string(c.disk_euler);
        if (!c.l2.is_none()) s += " l2=" + py::str(c.l2).cast<std::string>();
        return s + ">";
      });

  m.def(
      "cut",
      [](const py::object& V, const py::object& F, long long source, const std::string& method, const py::object& param,
         const std::string& classes, bool shorten, bool homology, const py::object& approximate,
         const py::object& progress, const py::object& cancel) {
        const MeshArrays arrays(V, F, "hcut.cut");
        arrays.check_source(source);
        if (method != "gu2002" && method != "crossing")
          throw py::value_error("hcut.cut: method must be 'gu2002' or 'crossing', got '" + method + "'");
        const std::string shape = param.is_none() ? "none" : param.cast<std::string>();
        if (shape != "none" && shape != "square" && shape != "circle")
          throw py::value_error("hcut.cut: param must be 'square', 'circle', 'none' or None, got '" + shape + "'");
        PipelineOptions o;
        o.source = static_cast<int>(source);
        o.run_gu2002 = method == "gu2002";
        o.run_crossing = method == "crossing";
        o.classes = class_rule(classes, "hcut.cut");
        o.shorten = shorten;
        o.compute_homology = homology;
        o.approximate = approximate_tolerance(approximate, "hcut.cut");
        o.param_square = shape == "square";
        o.param_circle = shape == "circle";
        std::unique_ptr<PipelineResult> r;
        LoadReport report;
        run_interruptible([&](const Progress& p) { r = run_on_arrays(arrays, o, p, report); }, progress, cancel);
        warn_repairs(report);
        MethodResult& mr = o.run_gu2002 ? *r->gu2002 : *r->crossing;
        ParamResult* p = o.param_square ? &*mr.square : o.param_circle ? &*mr.circle : nullptr;
        return make_result(*r, mr, p, o, method, shape);
      },
      py::arg("V"), py::arg("F"), py::arg("source"), py::arg("method") = "crossing", py::arg("param") = "square",
      py::kw_only(), py::arg("classes") = "paper", py::arg("shorten") = true, py::arg("homology") = true,
      py::arg("approximate") = py::none(), py::arg("progress") = py::none(), py::arg("cancel") = py::none(),
      R"(Cuts (V, F) into a disk from vertex `source` and parameterizes it: `hcut cut --json`.

method: 'crossing' (the paths-crossing method) or 'gu2002'; param: 'square', 'circle' or
None/'none'; classes: 'paper' or 'locus' (--classes); shorten=False is --no-shorten;
homology=False skips h1_red/h1_rho (then -1); approximate=T is --approximate T. Works on the
component that holds `source`.
Returns an hcut.CutResult. Raises hcut.InputError on bad input, hcut.AlgorithmError when an
internal check fails.)");
}

}  // namespace hcut::python
