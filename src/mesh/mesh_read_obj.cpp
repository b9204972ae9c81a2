// OBJ reader through tinyobjloader (faces of all groups/objects in file order, no triangulation by
// tinyobjloader: mesh_from_soup triangulates in the best-fit plane). Vertex order is the file's `v`
// order. The coordinates come from our own line scan (strtod, correctly rounded, so a saved mesh
// loads back bit for bit); tinyobjloader's number parser is close but not exact.
#include <tiny_obj_loader.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "mesh/errors.h"
#include "mesh/detail/mesh_readers.h"

namespace hcut::detail {
namespace {

// tinyobjloader reads an unparsable coordinate (also "nan") as 0 and drops faces with fewer than 3
// corners or bad indices without a word, so we scan the `v` and `f` lines ourselves first, to name
// the line of any such problem; the counts it finds are compared with tinyobjloader's result.
struct ObjScan {
  long long vertices = 0, faces = 0;
  std::vector<Vec3> points;  // correctly rounded (strtod): tinyobjloader's own parser is not exact
};

ObjScan scan_obj(const std::string& path) {
  auto fail = [&](long long line, const std::string& what) {
    throw InputError(path + ": line " + std::to_string(line) + ": " + what);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file");
  ObjScan scan;
  std::string line;
  long long number = 0;
  std::vector<std::pair<long long, long long>> absolute;  // (line, index) checked at the end
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string key;
    if (!(words >> key)) continue;
    if (key == "v") {
      const std::string what = "vertex " + std::to_string(scan.vertices);
      Vec3 p;
      for (int c = 0; c < 3; ++c) {
        std::string tok;
        if (!(words >> tok)) fail(number, what + " has fewer than 3 coordinates");
        errno = 0;
        char* end = nullptr;
        const double x = std::strtod(tok.c_str(), &end);
        if (*end != '\0') fail(number, what + ": '" + tok + "' is not a number");
        if (std::isnan(x))
          throw InputError(path + ": " + what + " has a NaN coordinate (line " + std::to_string(number) + ")");
        if (std::isinf(x))
          throw InputError(path + ": " + what + " has an infinite coordinate (line " + std::to_string(number) + ")");
        p[c] = x;
      }
      scan.points.push_back(p);
      ++scan.vertices;
    } else if (key == "f") {
      const std::string what = "face " + std::to_string(scan.faces);
      std::string tok;
      int corners = 0;
      while (words >> tok) {
        ++corners;
        errno = 0;
        char* end = nullptr;
        const long long idx = std::strtoll(tok.c_str(), &end, 10);
        if (end == tok.c_str() || (*end != '\0' && *end != '/'))
          fail(number, what + ": '" + tok + "' is not a vertex reference");
        if (idx == 0) fail(number, what + " uses vertex 0 (OBJ indices start at 1)");
        if (idx < 0 && idx < -scan.vertices)  // not -idx: idx may be LLONG_MIN
          fail(number, what + " uses relative vertex " + std::to_string(idx) + ", before the first vertex");
        if (idx > 0) absolute.push_back({number, idx});
      }
      if (corners < 3) fail(number, what + " has only " + std::to_string(corners) + " corners (a face needs 3)");
      ++scan.faces;
    }
  }
  for (const auto& [line_number, idx] : absolute)
    if (idx > scan.vertices)
      fail(line_number, "a face uses vertex " + std::to_string(idx) + ", out of range (the file has " +
                            std::to_string(scan.vertices) + " vertices)");
  return scan;
}

}  // namespace

PolygonSoup read_obj(const std::string& path, LoadReport& report) {
  ObjScan scan = scan_obj(path);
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
  if (static_cast<long long>(nv) != scan.vertices)
    throw InputError(path + ": the file has " + std::to_string(scan.vertices) + " 'v' lines, but tinyobjloader read " +
                     std::to_string(nv) + " vertices");
  soup.points = std::move(scan.points);  // same values, correctly rounded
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
  if (static_cast<long long>(soup.faces.size()) != scan.faces)
    throw InputError(path + ": the file has " + std::to_string(scan.faces) + " 'f' lines, but tinyobjloader read " +
                     std::to_string(soup.faces.size()) + " faces");
  report.declared_vertices = -1;  // OBJ declares no counts
  report.declared_faces = -1;
  return soup;
}

}  // namespace hcut::detail
