// Full-precision vertex coordinates for PLY files whose x, y, z are doubles.
//
// Why: OpenMesh's PLY reader hands coordinates to importers as single-precision floats even when
// the file stores doubles (checked: 0.12345678901234567 came back as 0.12345679104328156), and the
// exact geodesic and every measurement downstream would silently work on the rounded mesh. The
// connectivity OpenMesh reads is fine, so after it we read x, y, z again ourselves.
#pragma once

#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace hcut::detail {

struct PlyProperty {
  std::string type;  // scalar type, or the item type of a list
  std::string name;
  bool list = false;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

// Overwrites points (one per vertex, already read) with the file's x, y, z parsed in double
// precision. `body` is the offset of the first byte after the end_header line, `format` "ascii",
// "binary_little_endian" or "binary_big_endian"; the header was validated by the caller. Returns
// false (points untouched) when the layout does not let the coordinates be located without
// parsing lists: a list property in the vertex element or, for binary files, in an element before
// it. Throws hcut::InputError naming `path` when the body is shorter than the header says or a
// coordinate is not a number (NaN / Inf are kept: the soup's validation refuses them by name).
bool reread_ply_coordinates(const std::string& path, const std::string& content, std::size_t body,
                            const std::string& format, const std::vector<PlyElement>& elements,
                            std::vector<Vec3>& points);

}  // namespace hcut::detail
