#include "python/numpy_mesh.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "mesh/errors.h"
#include "mesh/polygon_soup.h"

namespace hcut::python {
namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtype_text(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

// Any object numpy can turn into an array (lists too), without forcing a dtype.
py::array as_array(const py::object& obj, const char* function, const char* name) {
  if (obj.is_none()) throw py::type_error(std::string(function) + ": " + name + " is None, expected an array");
  py::array a = py::array::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw py::type_error(std::string(function) + ": " + name + " cannot be read as a numpy array");
  }
  return a;
}

void check_n_by_3(const py::array& a, const char* function, const char* name, const char* rows) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(function) + ": " + name + " must have shape (" + rows + ", 3), got " +
                          shape_text(a));
  if (a.shape(0) > std::numeric_limits<int>::max() / 4)
    throw py::value_error(std::string(function) + ": " + name + " has too many rows (" + std::to_string(a.shape(0)) +
                          ")");
}

}  // namespace

MeshArrays::MeshArrays(const py::object& V, const py::object& F, const char* function) : function_(function) {
  V_ = as_array(V, function, "V");
  F_ = as_array(F, function, "F");
  if (!py::isinstance<py::array_t<double>>(V_) && !py::isinstance<py::array_t<float>>(V_))
    throw py::type_error(std::string(function) + ": V must be a float64 (or float32) array, got dtype " +
                         dtype_text(V_));
  if (!py::isinstance<py::array_t<int32_t>>(F_) && !py::isinstance<py::array_t<int64_t>>(F_))
    throw py::type_error(std::string(function) + ": F must be an int32 (or int64) array, got dtype " + dtype_text(F_));
  check_n_by_3(V_, function, "V", "n");
  check_n_by_3(F_, function, "F", "m");
  n_vertices_ = static_cast<int>(V_.shape(0));
  n_faces_ = static_cast<int>(F_.shape(0));
}

// Element access through byte strides: no contiguous copy of a sliced or transposed array.
PointAt MeshArrays::point_reader() const {
  const char* vdata = static_cast<const char*>(V_.data());
  const py::ssize_t vs0 = V_.strides(0), vs1 = V_.strides(1);
  const bool v64 = V_.itemsize() == 8;
  return [=](int i) {
    Vec3 p;
    for (int c = 0; c < 3; ++c) {
      const char* at = vdata + i * vs0 + c * vs1;
      p[c] = v64 ? *reinterpret_cast<const double*>(at) : *reinterpret_cast<const float*>(at);
    }
    return p;
  };
}

TriangleAt MeshArrays::triangle_reader() const {
  const char* fdata = static_cast<const char*>(F_.data());
  const py::ssize_t fs0 = F_.strides(0), fs1 = F_.strides(1);
  const bool f64 = F_.itemsize() == 8;
  return [=](int t) {
    std::array<int64_t, 3> c;
    for (int k = 0; k < 3; ++k) {
      const char* at = fdata + t * fs0 + k * fs1;
      c[k] = f64 ? *reinterpret_cast<const int64_t*>(at) : *reinterpret_cast<const int32_t*>(at);
    }
    return c;
  };
}

bool MeshArrays::same_as(const Mesh& mesh) const {
  if (static_cast<std::size_t>(n_vertices_) != mesh.n_vertices() ||
      static_cast<std::size_t>(n_faces_) != mesh.n_faces())
    return false;
  const PointAt point = point_reader();
  for (int i = 0; i < n_vertices_; ++i)
    if (point(i) != mesh.point(Mesh::VertexHandle(i))) return false;
  // The loader may re-orient a triangle (two corners swapped) and OpenMesh may start a face at any
  // corner: compare the vertex sets.
  const TriangleAt triangle = triangle_reader();
  for (int t = 0; t < n_faces_; ++t) {
    std::array<int64_t, 3> a = triangle(t), b;
    int k = 0;
    for (auto v : mesh.fv_range(Mesh::FaceHandle(t))) b[k++] = v.idx();
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b) return false;
  }
  return true;
}

Mesh MeshArrays::build(LoadReport* report, int keep_component_of) const {
  const PointAt point = point_reader();
  const TriangleAt triangle = triangle_reader();
  return mesh_from_triangles(n_vertices_, point, n_faces_, triangle, "(V, F)", report, keep_component_of);
}

void MeshArrays::check_source(long long source) const {
  if (source < 0 || source >= n_vertices_)
    throw InputError(std::string(function_) + ": source vertex " + std::to_string(source) + " out of range (V has " +
                     std::to_string(n_vertices_) + " vertices)");
}

void warn_repairs(const LoadReport& report) {
  if (report.warnings.empty()) return;
  const py::object warn = py::module_::import("warnings").attr("warn");
  const py::object category = py::module_::import("hcut").attr("InputWarning");
  for (const std::string& w : report.warnings) warn("(V, F): " + w, category, 2);
}

py::array_t<double> vertex_array(const Mesh& mesh) {
  py::array_t<double> V({static_cast<py::ssize_t>(mesh.n_vertices()), py::ssize_t{3}});
  auto v = V.mutable_unchecked<2>();
  for (auto vh : mesh.vertices()) {
    const Vec3& p = mesh.point(vh);
    for (int c = 0; c < 3; ++c) v(vh.idx(), c) = p[c];
  }
  return V;
}

py::array_t<int32_t> face_array(const Mesh& mesh) {
  py::array_t<int32_t> F({static_cast<py::ssize_t>(mesh.n_faces()), py::ssize_t{3}});
  auto f = F.mutable_unchecked<2>();
  for (auto fh : mesh.faces()) {
    int k = 0;
    for (auto vh : mesh.fv_range(fh)) {
      if (k < 3) f(fh.idx(), k) = vh.idx();
      ++k;
    }
  }
  return F;
}

py::array_t<double> to_array(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<int32_t> to_array(const std::vector<int>& values) {
  py::array_t<int32_t> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> take_uv_array(std::vector<Vec2>&& uv) {
  static_assert(sizeof(Vec2) == 2 * sizeof(double), "Vec2 must be two packed doubles");
  auto* owned = new std::vector<Vec2>(std::move(uv));
  const py::capsule base(owned, [](void* p) { delete static_cast<std::vector<Vec2>*>(p); });
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size()), py::ssize_t{2}}, {2 * d, d},
                             reinterpret_cast<const double*>(owned->data()), base);
}

}  // namespace hcut::python
