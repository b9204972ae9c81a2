// OBJ reader through tinyobjloader (double precision: its CMake package defines TINYOBJLOADER_USE_DOUBLE).
// Vertex order is the file's `v` order; faces of all groups/objects in file order; no triangulation
// by tinyobjloader (mesh_from_soup triangulates in the best-fit plane).
#include <tiny_obj_loader.h>

#include <sstream>

#include "mesh/errors.h"
#include "mesh/mesh_readers.h"

namespace hcut::detail {

PolygonSoup read_obj(const std::string& path, LoadReport& report) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  // No material base dir: a missing .mtl is only a tinyobj warning, which we do not need.
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str(), nullptr,
                                   /*triangulate=*/false);
  auto first_line = [](const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
  };
  if (!ok) throw InputError(path + ": cannot read OBJ: " + (err.empty() ? "unknown error" : first_line(err)));
  if (!err.empty()) throw InputError(path + ": " + first_line(err));
  // tinyobjloader reports skipped/invalid face indices as warnings: treat those as errors.
  if (warn.find("index") != std::string::npos || warn.find("Index") != std::string::npos)
    throw InputError(path + ": " + first_line(warn));

  PolygonSoup soup;
  const size_t nv = attrib.vertices.size() / 3;
  soup.points.resize(nv);
  for (size_t i = 0; i < nv; ++i)
    soup.points[i] = Vec3(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
  for (const auto& shape : shapes) {
    size_t offset = 0;
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const size_t n = shape.mesh.num_face_vertices[f];
      std::vector<int> face(n);
      for (size_t k = 0; k < n; ++k) face[k] = shape.mesh.indices[offset + k].vertex_index;
      offset += n;
      soup.faces.push_back(std::move(face));
    }
  }
  report.declared_vertices = -1;
  report.declared_faces = -1;
  return soup;
}

}  // namespace hcut::detail
