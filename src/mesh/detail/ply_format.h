// The PLY format (Turk 1994; http://paulbourke.net/dataformats/ply/), read by our own code.
//
// Why our own: OpenMesh's PLY reader hung on malformed headers and bodies (each fuzz target found
// new cases: glued keywords, NUL bytes, odd version strings, control characters read as
// whitespace by its token stream) and hands double coordinates over as floats. Ours checks every
// byte it reads against the file's end, so a bad file is an InputError, never a hang.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mesh/polygon_soup.h"

namespace hcut::detail {

struct PlyProperty {
  std::string name;
  std::string type;        // scalar type, or the item type of a list
  std::string count_type;  // a list's count type; empty for a scalar
  bool list() const { return !count_type.empty(); }
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;  // "ascii", "binary_little_endian" or "binary_big_endian"
  std::vector<PlyElement> elements;  // in file order
  std::size_t body = 0;              // offset of the first byte after the end_header line
  long long vertices = 0, faces = 0;  // the "vertex" and "face" elements' counts
};

// Size in bytes of a PLY scalar type ("float", "uint8", ...); 0 for an unknown name.
int ply_scalar_size(const std::string& type);

// Parses and checks the header of `content` (the whole file): magic line, exactly one format line of
// version 1.0, elements with counts, properties of known types, a "vertex" element with scalar x, y,
// z and a "face" element with an integer list vertex_indices (or vertex_index). Only printable ASCII
// outside comments. Throws hcut::InputError naming `path` and the offending line.
PlyHeader parse_ply_header(const std::string& path, const std::string& content);

// Reads the body described by `header`: the vertices' x, y, z in double precision and the faces'
// vertex index lists; every other element and property is skipped. ASCII bodies hold one element
// per line, each number whole and in its type's range. Throws hcut::InputError naming `path` on a
// truncated body, a malformed number, a list count that does not fit, or an index outside int.
PolygonSoup read_ply_body(const std::string& path, const std::string& content, const PlyHeader& header);

}  // namespace hcut::detail
