// numpy arrays <-> the engine's Mesh, for the Python module.
//
// Input arrays are read in place (any strides): V float64 or float32 of shape (n, 3), F int32 or
// int64 of shape (m, 3), 0-based. The Mesh built from them is the only copy. Wrong type, dtype or
// shape raise TypeError / ValueError naming the argument; NaN, infinite or huge coordinates,
// indices out of range and every loader check (non-manifold, non-orientable, duplicate faces...)
// raise hcut.InputError with the loader's message, prefixed "(V, F): ".
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_io.h"
#include "mesh/polygon_soup.h"

namespace hcut::python {

namespace py = pybind11;

// The arrays of one call, checked for type and shape (with the GIL); build() may then run without it.
class MeshArrays {
 public:
  // `function` names the caller in messages ("hcut.cut").
  MeshArrays(const py::object& V, const py::object& F, const char* function);
  int n_vertices() const { return n_vertices_; }
  int n_faces() const { return n_faces_; }
  // Validates and builds the mesh; throws hcut::InputError. Needs no GIL (the arrays are kept alive
  // by this object, which the caller holds). The repairs it made are in `report`'s warnings.
  // keep_component_of >= 0: only that vertex's component (mesh_from_triangles).
  Mesh build(LoadReport* report, int keep_component_of = -1) const;
  // Whether these arrays are `mesh`'s vertices and triangles, as build() would make them from them
  // (same points, and each triangle the same three vertices as the mesh's face of its index): read
  // in place, without building a mesh. Needs no GIL.
  bool same_as(const Mesh& mesh) const;
  // Checks a source vertex index against V's rows (hcut.InputError).
  void check_source(long long source) const;

 private:
  PointAt point_reader() const;
  TriangleAt triangle_reader() const;

  py::array V_, F_;
  int n_vertices_ = 0, n_faces_ = 0;
  const char* function_;
};

// Issues each of the report's warnings as an hcut.InputWarning ("(V, F): ..."). Needs the GIL.
void warn_repairs(const LoadReport& report);

// Returns the mesh's vertices (n x 3 float64) and faces (m x 3 int32), in index order.
py::array_t<double> vertex_array(const Mesh& mesh);
py::array_t<int32_t> face_array(const Mesh& mesh);

// Array helpers for results.
py::array_t<double> to_array(const std::vector<double>& values);
py::array_t<int32_t> to_array(const std::vector<int>& values);

// The vector's own storage as a 1-D array, without a copy: the array keeps the vector alive.
template <typename T>
py::array_t<T> take_array(std::vector<T>&& values) {
  auto* owned = new std::vector<T>(std::move(values));
  const py::capsule base(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({static_cast<py::ssize_t>(owned->size())}, {static_cast<py::ssize_t>(sizeof(T))}, owned->data(),
                        base);
}
// UV coordinates as an (n, 2) float64 array over the vector's storage, without a copy.
py::array_t<double> take_uv_array(std::vector<Vec2>&& uv);

}  // namespace hcut::python
