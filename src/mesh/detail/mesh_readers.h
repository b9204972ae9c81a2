// The per-format readers behind load_mesh (internal to src/mesh): each fills a raw polygon soup and
// the declared counts, and throws hcut::InputError("<path>: ...") for what it can see itself
// (missing header, truncation, unparsable numbers). Validation of the soup is mesh_from_soup's job.
#pragma once

#include <string>

#include "mesh/mesh_io.h"
#include "mesh/polygon_soup.h"

namespace hcut::detail {

// `content` is the whole file.
PolygonSoup read_off(const std::string& path, const std::string& content, LoadReport& report);
PolygonSoup read_obj(const std::string& path, LoadReport& report);
// PLY by our own reader (detail/ply_format.h); STL through OpenMesh's reader (with a soup-collecting
// importer) plus our own size checks.
PolygonSoup read_ply(const std::string& path, const std::string& content, LoadReport& report);
PolygonSoup read_stl(const std::string& path, const std::string& content, LoadReport& report);

}  // namespace hcut::detail
