// hcut.load(path) -> (V, F)
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "mesh/mesh_io.h"
#include "python/bindings.h"
#include "python/interruptible_call.h"
#include "python/numpy_mesh.h"

namespace hcut::python {

void bind_load(py::module_& m) {
  m.def(
      "load",
      [](const std::filesystem::path& path) {
        const std::string name = path.string();
        std::unique_ptr<const Mesh> mesh;  // made in place: assigning a Mesh copies it
        LoadReport report;
        // Off the GIL; a Ctrl-C meanwhile is raised when the file is read (the loaders do not poll).
        run_interruptible([&](const Progress&) { mesh.reset(new Mesh(load_mesh(name, &report))); }, py::none(),
                          py::none());
        const py::object warn = py::module_::import("warnings").attr("warn");
        const py::object category = py::module_::import("hcut").attr("InputWarning");
        for (const std::string& w : report.warnings) warn(name + ": " + w, category, 2);
        return py::make_tuple(vertex_array(*mesh), face_array(*mesh));
      },
      py::arg("path"),
      R"(Reads a mesh file (OFF, OBJ, PLY, STL) with the CLI's checks.

Returns (V, F): V float64 (n, 3) in the file's vertex order, F int32 (m, 3), polygons
triangulated (the triangles of face k follow those of face k-1). Raises hcut.InputError with
the CLI's message ("<path>: <what is wrong>") on bad input; repairs (re-orientation, ...) are
reported as hcut.InputWarning warnings.)");
}

}  // namespace hcut::python
