// PLY: our own header and body reader (detail/ply_format.h).
#include "mesh/detail/mesh_readers.h"
#include "mesh/detail/ply_format.h"
#include "mesh/errors.h"

namespace hcut::detail {

PolygonSoup read_ply(const std::string& path, const std::string& content, LoadReport& report) {
  const PlyHeader header = parse_ply_header(path, content);
  report.declared_vertices = static_cast<int>(header.vertices);
  report.declared_faces = static_cast<int>(header.faces);
  PolygonSoup soup = read_ply_body(path, content, header);
  if (static_cast<long long>(soup.points.size()) != header.vertices ||
      static_cast<long long>(soup.faces.size()) != header.faces)
    throw InputError(path + ": malformed PLY: the header declares " + std::to_string(header.vertices) +
                     " vertices and " + std::to_string(header.faces) + " faces, but " +
                     std::to_string(soup.points.size()) + " vertices and " + std::to_string(soup.faces.size()) +
                     " faces were read");
  return soup;
}

}  // namespace hcut::detail
