// parse_ply_header: see detail/ply_format.h.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "mesh/detail/ply_format.h"
#include "mesh/errors.h"

namespace hcut::detail {

int ply_scalar_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

namespace {

bool is_float_type(const std::string& t) { return t == "float" || t == "float32" || t == "double" || t == "float64"; }

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace

PlyHeader parse_ply_header(const std::string& path, const std::string& content) {
  auto fail = [&](const std::string& what) { throw InputError(path + ": " + what); };
  if (content.compare(0, 3, "ply") != 0 || (content.size() > 3 && content[3] != '\n' && content[3] != '\r'))
    fail("not a PLY file (it does not start with 'ply')");
  // 'end_header' must be a line of its own.
  size_t end = content.find("\nend_header");
  while (end != std::string::npos && end + 11 < content.size() && content[end + 11] != '\n' &&
         content[end + 11] != '\r')
    end = content.find("\nend_header", end + 1);
  if (end == std::string::npos) fail("truncated PLY header (no 'end_header' line)");
  ++end;

  PlyHeader h;
  const std::size_t eol = content.find('\n', end);
  h.body = eol == std::string::npos ? content.size() : eol + 1;
  h.vertices = h.faces = -1;
  std::set<std::string> element_names;
  std::set<std::string> property_names;  // of the current element
  std::size_t pos = 0;
  for (int line_number = 1; pos < end; ++line_number) {
    std::size_t stop = content.find('\n', pos);
    if (stop == std::string::npos || stop > end) stop = end;
    std::string line = content.substr(pos, stop - pos);
    pos = stop + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const bool comment = line.compare(0, 7, "comment") == 0 || line.compare(0, 8, "obj_info") == 0;
    // Control bytes anywhere, and non-ASCII outside comments, are not PLY.
    for (const char ch : line) {
      const auto c = static_cast<unsigned char>(ch);
      if ((c < 0x20 && c != '\t') || c == 0x7f || (c >= 0x80 && !comment)) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", c);
        fail("malformed PLY header: byte " + std::string(hex) + " on line " + std::to_string(line_number) +
             " (a header is ASCII text)");
      }
    }
    const std::vector<std::string> w = split_words(line);
    const std::string where = "PLY header line " + std::to_string(line_number) + " ('" + line.substr(0, 60) + "')";
    if (line_number == 1 || comment || w.empty()) continue;
    if (w[0] == "format") {
      // Only version 1.0 exists.
      if (!h.format.empty()) fail("a second format line in " + where);
      if (!h.elements.empty()) fail("the format line follows an element in " + where);
      if (w.size() != 3) fail("malformed " + where);
      h.format = w[1];
      char* end_of_number = nullptr;
      const double v = std::strtod(w[2].c_str(), &end_of_number);
      if (end_of_number != w[2].c_str() + w[2].size()) fail("malformed " + where);
      if (v != 1.0) fail("unsupported PLY version '" + w[2].substr(0, 20) + "' (only 1.0 exists) in " + where);
      if (h.format != "ascii" && h.format != "binary_little_endian" && h.format != "binary_big_endian")
        fail("unknown PLY format '" + h.format.substr(0, 40) + "'");
    } else if (w[0] == "element") {
      if (w.size() != 3) fail("malformed " + where);
      errno = 0;
      char* end_of_number = nullptr;
      const long long n = std::strtoll(w[2].c_str(), &end_of_number, 10);
      if (end_of_number != w[2].c_str() + w[2].size() || n < 0 || n > 2000000000LL || errno == ERANGE)
        fail("bad element count in " + where);
      if (!element_names.insert(w[1]).second) fail("a second element '" + w[1].substr(0, 40) + "' in " + where);
      property_names.clear();
      h.elements.push_back({w[1], n, {}});
      if (w[1] == "vertex") h.vertices = n;
      if (w[1] == "face") h.faces = n;
    } else if (w[0] == "property") {
      if (h.elements.empty()) fail("property before any element in " + where);
      PlyProperty p;
      if (w.size() == 5 && w[1] == "list") {
        p = {w[4], w[3], w[2]};
        if (!ply_scalar_size(p.count_type) || is_float_type(p.count_type) || !ply_scalar_size(p.type))
          fail("malformed " + where + " (a list needs an integer count type and a known item type)");
      } else if (w.size() == 3 && w[1] != "list") {
        p = {w[2], w[1], ""};
        if (!ply_scalar_size(p.type)) fail("unknown property type '" + p.type.substr(0, 20) + "' in " + where);
      } else {
        fail("malformed " + where);
      }
      if (!property_names.insert(p.name).second) fail("a second property '" + p.name.substr(0, 40) + "' in " + where);
      h.elements.back().properties.push_back(p);
    } else {
      fail("malformed " + where);
    }
  }
  if (h.format.empty()) fail("the PLY header has no format line");
  if (h.vertices < 0) fail("the PLY header declares no vertex element");
  if (h.faces < 0) fail("the PLY header declares no face element");
  for (const PlyElement& el : h.elements) {
    int xyz = 0, index_lists = 0;
    for (const PlyProperty& p : el.properties) {
      if (!p.list() && (p.name == "x" || p.name == "y" || p.name == "z")) ++xyz;
      if (p.list() && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        ++index_lists;
        if (is_float_type(p.type)) fail("the PLY face element's " + p.name + " list holds " + p.type + "s, not integers");
      }
    }
    if (el.name == "vertex" && xyz != 3) fail("the PLY vertex element lacks x, y, z properties");
    if (el.name == "face" && index_lists != 1)
      fail("the PLY face element needs one vertex_indices list (it has " + std::to_string(index_lists) + ")");
  }
  return h;
}

}  // namespace hcut::detail
